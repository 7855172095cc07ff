# Accident route 2 of 5: crash scene in the right lane of town01_grid.
name: Accident_2
extends: Accident
town: town01_grid
keypoints: [[20, 194.75], [132, 194.75]]
weather: 6
trigger: {from: route, s: 12}
parameters:
  distance: 43
  direction: right
  speed: 56
