# ParkingCrossingPedestrian route 3 of 5: a walker steps out in front of a parked car on town05_parking.
name: ParkingCrossingPedestrian_3
extends: ParkingCrossingPedestrian
town: town05_parking
keypoints: [[15, 181.4], [155, 181.4]]
weather: 20
trigger: {from: route, s: 12}
parameters:
  distance: 45
  direction: right
  crossing_angle: 11
