# ParkingExit route 3 of 5: the ego starts in a parking slot on town05_parking.
name: ParkingExit_3
extends: ParkingExit
town: town05_parking
keypoints: [[30, 181.4], [165, 181.4]]
weather: 1
trigger: {from: route, s: 0}
parameters:
  direction: right
  front_vehicle_distance: 9
  behind_vehicle_distance: 9
