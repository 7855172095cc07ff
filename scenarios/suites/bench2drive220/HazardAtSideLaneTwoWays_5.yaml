# HazardAtSideLaneTwoWays route 5 of 5: two cyclists on the two-way road of town06_rural.
name: HazardAtSideLaneTwoWays_5
extends: HazardAtSideLaneTwoWays
town: town06_rural
keypoints: [[300, -1.5], [434, -1.5]]
weather: 2
trigger: {from: route, s: 11}
parameters:
  distance: 45
  frequency: 77
  bicycle_speed: 10
  bicycle_drive_distance: 89
