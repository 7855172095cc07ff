# ParkingCutIn route 5 of 5: a parked car pulls out on town05_parking.
name: ParkingCutIn_5
extends: ParkingCutIn
town: town05_parking
keypoints: [[165, 178.6], [25, 178.6]]
weather: 23
trigger: {from: route, s: 13}
parameters:
  direction: right
