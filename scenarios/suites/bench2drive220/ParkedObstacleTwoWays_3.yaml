# ParkedObstacleTwoWays route 3 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ParkedObstacleTwoWays_3
extends: ParkedObstacleTwoWays
town: town06_rural
keypoints: [[160, -1.5], [290, -1.5]]
weather: 20
trigger: {from: route, s: 12}
parameters:
  distance: 42
  frequency_min: 48
  frequency_max: 146
  flow_half_length: 60
