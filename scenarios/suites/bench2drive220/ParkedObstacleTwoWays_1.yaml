# ParkedObstacleTwoWays route 1 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ParkedObstacleTwoWays_1
extends: ParkedObstacleTwoWays
town: town06_rural
keypoints: [[20, -1.5], [150, -1.5]]
weather: 19
trigger: {from: route, s: 12}
parameters:
  distance: 41
  frequency_min: 36
  frequency_max: 113
  flow_half_length: 60
