# AccidentTwoWays route 5 of 5: obstacle on the single-lane two-way road of town06_rural.
name: AccidentTwoWays_5
extends: AccidentTwoWays
town: town06_rural
keypoints: [[300, -1.5], [430, -1.5]]
weather: 5
trigger: {from: route, s: 12}
parameters:
  distance: 41
  frequency_min: 47
  frequency_max: 116
