# ConstructionObstacleTwoWays route 3 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ConstructionObstacleTwoWays_3
extends: ConstructionObstacleTwoWays
town: town06_rural
keypoints: [[160, -1.5], [290, -1.5]]
weather: 11
trigger: {from: route, s: 12}
parameters:
  distance: 40
  frequency_min: 52
  frequency_max: 154
