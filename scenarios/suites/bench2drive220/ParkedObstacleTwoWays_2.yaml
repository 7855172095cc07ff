# ParkedObstacleTwoWays route 2 of 5: obstacle on the single-lane two-way road of town06_rural.
name: ParkedObstacleTwoWays_2
extends: ParkedObstacleTwoWays
town: town06_rural
keypoints: [[480, 1.5], [350, 1.5]]
weather: 6
trigger: {from: route, s: 12}
parameters:
  distance: 44
  frequency_min: 49
  frequency_max: 151
  flow_half_length: 60
