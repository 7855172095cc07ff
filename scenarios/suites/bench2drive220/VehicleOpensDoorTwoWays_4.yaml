# VehicleOpensDoorTwoWays route 4 of 5: a parked car opens its door on town05_parking.
name: VehicleOpensDoorTwoWays_4
extends: VehicleOpensDoorTwoWays
town: town05_parking
keypoints: [[345, 1.4], [205, 1.4]]
weather: 9
trigger: {from: route, s: 12}
parameters:
  distance: 48
  frequency_min: 31
  frequency_max: 95
