# Accident route 3 of 5: crash scene in the right lane of town08_dos_wide.
name: Accident_3
extends: Accident
town: town08_dos_wide
keypoints: [[-380, -10], [-260, -10]]
weather: 11
trigger: {from: route, s: 12}
parameters:
  distance: 43
  direction: right
  speed: 56
