# ParkingExit route 4 of 5: the ego starts in a parking slot on town05_parking.
name: ParkingExit_4
extends: ParkingExit
town: town05_parking
keypoints: [[330, 1.4], [195, 1.4]]
weather: 7
trigger: {from: route, s: 0}
parameters:
  direction: right
  front_vehicle_distance: 9
  behind_vehicle_distance: 9
