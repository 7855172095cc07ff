# ParkedObstacleTwoWays route 5 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ParkedObstacleTwoWays_5
extends: ParkedObstacleTwoWays
town: town06_rural
keypoints: [[300, -1.5], [430, -1.5]]
weather: 21
trigger: {from: route, s: 12}
parameters:
  distance: 40
  frequency_min: 32
  frequency_max: 153
  flow_half_length: 60
