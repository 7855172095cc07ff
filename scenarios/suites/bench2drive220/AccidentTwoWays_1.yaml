# AccidentTwoWays route 1 of 5: obstacle on the single-lane two-way road of town06_rural.
name: AccidentTwoWays_1
extends: AccidentTwoWays
town: town06_rural
keypoints: [[20, -1.5], [150, -1.5]]
weather: 2
trigger: {from: route, s: 12}
parameters:
  distance: 41
  frequency_min: 45
  frequency_max: 178
