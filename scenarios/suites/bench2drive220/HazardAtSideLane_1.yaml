# HazardAtSideLane route 1 of 5: two cyclists in the right lane of town08_dos_wide.
name: HazardAtSideLane_1
extends: HazardAtSideLane
town: town08_dos_wide
keypoints: [[10, -380], [10, -240]]
weather: 25
trigger: {from: route, s: 12}
parameters:
  distance: 43
  speed: 47
  bicycle_speed: 11
  bicycle_drive_distance: 62
