# Accident route 1 of 5: crash scene in the right lane of town01_grid.
name: Accident_1
extends: Accident
town: town01_grid
keypoints: [[205.25, 20], [205.25, 125]]
weather: 0
trigger: {from: route, s: 12}
parameters:
  distance: 40
  direction: right
  speed: 55
