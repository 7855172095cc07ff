# ConstructionObstacleTwoWays route 5 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ConstructionObstacleTwoWays_5
extends: ConstructionObstacleTwoWays
town: town06_rural
keypoints: [[300, -1.5], [430, -1.5]]
weather: 12
trigger: {from: route, s: 12}
parameters:
  distance: 43
  frequency_min: 45
  frequency_max: 143
