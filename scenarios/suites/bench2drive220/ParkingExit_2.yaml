# ParkingExit route 2 of 5: the ego starts in a parking slot on town05_parking.
name: ParkingExit_2
extends: ParkingExit
town: town05_parking
keypoints: [[210, -1.4], [345, -1.4]]
weather: 22
trigger: {from: route, s: 0}
parameters:
  direction: right
  front_vehicle_distance: 9
  behind_vehicle_distance: 9
