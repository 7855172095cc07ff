# AccidentTwoWays route 3 of 5: obstacle on the single-lane two-way road of town06_rural.
name: AccidentTwoWays_3
extends: AccidentTwoWays
town: town06_rural
keypoints: [[160, -1.5], [290, -1.5]]
weather: 3
trigger: {from: route, s: 12}
parameters:
  distance: 42
  frequency_min: 41
  frequency_max: 129
