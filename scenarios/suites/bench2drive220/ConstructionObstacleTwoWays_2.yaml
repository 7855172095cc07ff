# ConstructionObstacleTwoWays route 2 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ConstructionObstacleTwoWays_2
extends: ConstructionObstacleTwoWays
town: town06_rural
keypoints: [[480, 1.5], [350, 1.5]]
weather: 25
trigger: {from: route, s: 12}
parameters:
  distance: 42
  frequency_min: 47
  frequency_max: 179
