# VehicleOpensDoorTwoWays route 5 of 5: a parked car opens its door on town05_parking.
name: VehicleOpensDoorTwoWays_5
extends: VehicleOpensDoorTwoWays
town: town05_parking
keypoints: [[165, 178.6], [25, 178.6]]
weather: 14
trigger: {from: route, s: 12}
parameters:
  distance: 57
  frequency_min: 33
  frequency_max: 93
