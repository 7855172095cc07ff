# ParkingCutIn route 2 of 5: a parked car pulls out on town05_parking.
name: ParkingCutIn_2
extends: ParkingCutIn
town: town05_parking
keypoints: [[195, -1.4], [335, -1.4]]
weather: 6
trigger: {from: route, s: 13}
parameters:
  direction: right
