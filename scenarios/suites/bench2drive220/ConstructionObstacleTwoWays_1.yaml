# ConstructionObstacleTwoWays route 1 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ConstructionObstacleTwoWays_1
extends: ConstructionObstacleTwoWays
town: town06_rural
keypoints: [[20, -1.5], [150, -1.5]]
weather: 10
trigger: {from: route, s: 12}
parameters:
  distance: 42
  frequency_min: 48
  frequency_max: 111
