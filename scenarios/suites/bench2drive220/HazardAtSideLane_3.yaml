# HazardAtSideLane route 3 of 5: two cyclists in the right lane of town01_grid.
name: HazardAtSideLane_3
extends: HazardAtSideLane
town: town01_grid
keypoints: [[205.25, 20], [205.25, 160]]
weather: 9
trigger: {from: route, s: 12}
parameters:
  distance: 44
  speed: 59
  bicycle_speed: 9
  bicycle_drive_distance: 43
