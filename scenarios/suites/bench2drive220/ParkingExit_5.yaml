# ParkingExit route 5 of 5: the ego starts in a parking slot on town05_parking.
name: ParkingExit_5
extends: ParkingExit
town: town05_parking
keypoints: [[150, 178.6], [15, 178.6]]
weather: 12
trigger: {from: route, s: 0}
parameters:
  direction: right
  front_vehicle_distance: 9
  behind_vehicle_distance: 9
