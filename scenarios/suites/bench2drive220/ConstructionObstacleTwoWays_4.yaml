# ConstructionObstacleTwoWays route 4 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ConstructionObstacleTwoWays_4
extends: ConstructionObstacleTwoWays
town: town06_rural
keypoints: [[340, 1.5], [210, 1.5]]
weather: 26
trigger: {from: route, s: 12}
parameters:
  distance: 41
  frequency_min: 60
  frequency_max: 116
