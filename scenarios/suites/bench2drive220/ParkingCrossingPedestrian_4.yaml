# ParkingCrossingPedestrian route 4 of 5: a walker steps out in front of a parked car on town05_parking.
name: ParkingCrossingPedestrian_4
extends: ParkingCrossingPedestrian
town: town05_parking
keypoints: [[345, 1.4], [205, 1.4]]
weather: 26
trigger: {from: route, s: 12}
parameters:
  distance: 44
  direction: right
  crossing_angle: 9
