# Accident route 5 of 5: crash scene in the right lane of town04_arterial.
name: Accident_5
extends: Accident
town: town04_arterial
keypoints: [[220, -5.25], [355, -5.25]]
weather: 23
trigger: {from: route, s: 12}
parameters:
  distance: 42
  direction: right
  speed: 55
