# AccidentTwoWays route 4 of 5: obstacle on the single-lane two-way road of town06_rural.
name: AccidentTwoWays_4
extends: AccidentTwoWays
town: town06_rural
keypoints: [[340, 1.5], [210, 1.5]]
weather: 18
trigger: {from: route, s: 12}
parameters:
  distance: 42
  frequency_min: 60
  frequency_max: 171
