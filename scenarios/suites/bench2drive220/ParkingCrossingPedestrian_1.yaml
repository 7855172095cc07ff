# ParkingCrossingPedestrian route 1 of 5: a walker steps out in front of a parked car on town05_parking.
name: ParkingCrossingPedestrian_1
extends: ParkingCrossingPedestrian
town: town05_parking
keypoints: [[15, -1.4], [155, -1.4]]
weather: 8
trigger: {from: route, s: 12}
parameters:
  distance: 37
  direction: right
  crossing_angle: 4
