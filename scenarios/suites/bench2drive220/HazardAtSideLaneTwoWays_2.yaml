# HazardAtSideLaneTwoWays route 2 of 5: two cyclists on the two-way road of town06_rural.
name: HazardAtSideLaneTwoWays_2
extends: HazardAtSideLaneTwoWays
town: town06_rural
keypoints: [[480, 1.5], [346, 1.5]]
weather: 13
trigger: {from: route, s: 11}
parameters:
  distance: 44
  frequency: 83
  bicycle_speed: 10
  bicycle_drive_distance: 98
