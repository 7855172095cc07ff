# ParkingCutIn route 1 of 5: a parked car pulls out on town05_parking.
name: ParkingCutIn_1
extends: ParkingCutIn
town: town05_parking
keypoints: [[15, -1.4], [155, -1.4]]
weather: 0
trigger: {from: route, s: 13}
parameters:
  direction: right
