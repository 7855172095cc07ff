# HazardAtSideLaneTwoWays route 1 of 5: two cyclists on the two-way road of town06_rural.
name: HazardAtSideLaneTwoWays_1
extends: HazardAtSideLaneTwoWays
town: town06_rural
keypoints: [[20, -1.5], [154, -1.5]]
weather: 0
trigger: {from: route, s: 11}
parameters:
  distance: 44
  frequency: 97
  bicycle_speed: 7
  bicycle_drive_distance: 102
