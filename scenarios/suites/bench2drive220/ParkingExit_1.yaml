# ParkingExit route 1 of 5: the ego starts in a parking slot on town05_parking.
name: ParkingExit_1
extends: ParkingExit
town: town05_parking
keypoints: [[30, -1.4], [165, -1.4]]
weather: 15
trigger: {from: route, s: 0}
parameters:
  direction: right
  front_vehicle_distance: 9
  behind_vehicle_distance: 9
