# ParkingCrossingPedestrian route 5 of 5: a walker steps out in front of a parked car on town05_parking.
name: ParkingCrossingPedestrian_5
extends: ParkingCrossingPedestrian
town: town05_parking
keypoints: [[165, 178.6], [25, 178.6]]
weather: 5
trigger: {from: route, s: 12}
parameters:
  distance: 43
  direction: right
  crossing_angle: 6
