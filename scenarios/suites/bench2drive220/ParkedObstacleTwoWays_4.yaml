# ParkedObstacleTwoWays route 4 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ParkedObstacleTwoWays_4
extends: ParkedObstacleTwoWays
town: town06_rural
keypoints: [[340, 1.5], [210, 1.5]]
weather: 7
trigger: {from: route, s: 12}
parameters:
  distance: 43
  frequency_min: 56
  frequency_max: 148
  flow_half_length: 60
