# HazardAtSideLane route 4 of 5: two cyclists in the right lane of town01_grid.
name: HazardAtSideLane_4
extends: HazardAtSideLane
town: town01_grid
keypoints: [[20, 194.75], [160, 194.75]]
weather: 14
trigger: {from: route, s: 12}
parameters:
  distance: 43
  speed: 33
  bicycle_speed: 10
  bicycle_drive_distance: 55
