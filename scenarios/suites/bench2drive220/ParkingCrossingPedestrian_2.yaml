# ParkingCrossingPedestrian route 2 of 5: a walker steps out in front of a parked car on town05_parking.
name: ParkingCrossingPedestrian_2
extends: ParkingCrossingPedestrian
town: town05_parking
keypoints: [[195, -1.4], [335, -1.4]]
weather: 13
trigger: {from: route, s: 12}
parameters:
  distance: 40
  direction: right
  crossing_angle: 9
