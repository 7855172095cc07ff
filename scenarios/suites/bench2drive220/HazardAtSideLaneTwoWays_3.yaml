# HazardAtSideLaneTwoWays route 3 of 5: two cyclists on the two-way road of town06_rural.
name: HazardAtSideLaneTwoWays_3
extends: HazardAtSideLaneTwoWays
town: town06_rural
keypoints: [[160, -1.5], [294, -1.5]]
weather: 1
trigger: {from: route, s: 11}
parameters:
  distance: 45
  frequency: 82
  bicycle_speed: 9
  bicycle_drive_distance: 98
