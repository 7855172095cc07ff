# HazardAtSideLaneTwoWays route 4 of 5: two cyclists on the two-way road of town06_rural.
name: HazardAtSideLaneTwoWays_4
extends: HazardAtSideLaneTwoWays
town: town06_rural
keypoints: [[340, 1.5], [206, 1.5]]
weather: 14
trigger: {from: route, s: 11}
parameters:
  distance: 43
  frequency: 99
  bicycle_speed: 11
  bicycle_drive_distance: 110
