# VehicleOpensDoorTwoWays route 3 of 5: a parked car opens its door on town05_parking.
name: VehicleOpensDoorTwoWays_3
extends: VehicleOpensDoorTwoWays
town: town05_parking
keypoints: [[15, 181.4], [155, 181.4]]
weather: 3
trigger: {from: route, s: 12}
parameters:
  distance: 40
  frequency_min: 32
  frequency_max: 94
