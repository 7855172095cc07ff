# VehicleOpensDoorTwoWays route 2 of 5: a parked car opens its door on town05_parking.
name: VehicleOpensDoorTwoWays_2
extends: VehicleOpensDoorTwoWays
town: town05_parking
keypoints: [[195, -1.4], [335, -1.4]]
weather: 25
trigger: {from: route, s: 12}
parameters:
  distance: 50
  frequency_min: 38
  frequency_max: 98
