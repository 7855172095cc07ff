# VehicleOpensDoorTwoWays route 1 of 5: a parked car opens its door on town05_parking.
name: VehicleOpensDoorTwoWays_1
extends: VehicleOpensDoorTwoWays
town: town05_parking
keypoints: [[15, -1.4], [155, -1.4]]
weather: 19
trigger: {from: route, s: 12}
parameters:
  distance: 58
  frequency_min: 37
  frequency_max: 95
