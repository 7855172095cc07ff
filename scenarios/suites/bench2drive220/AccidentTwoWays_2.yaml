# AccidentTwoWays route 2 of 5: obstacle on the single-lane two-way road of town06_rural.
name: AccidentTwoWays_2
extends: AccidentTwoWays
town: town06_rural
keypoints: [[480, 1.5], [350, 1.5]]
weather: 15
trigger: {from: route, s: 12}
parameters:
  distance: 41
  frequency_min: 59
  frequency_max: 156
