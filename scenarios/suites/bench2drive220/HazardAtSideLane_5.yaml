# HazardAtSideLane route 5 of 5: two cyclists in the right lane of town08_dos_wide.
name: HazardAtSideLane_5
extends: HazardAtSideLane
town: town08_dos_wide
keypoints: [[-380, -10], [-240, -10]]
weather: 21
trigger: {from: route, s: 12}
parameters:
  distance: 44
  speed: 48
  bicycle_speed: 9
  bicycle_drive_distance: 77
