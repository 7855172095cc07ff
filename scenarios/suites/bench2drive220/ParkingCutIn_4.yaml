# ParkingCutIn route 4 of 5: a parked car pulls out on town05_parking.
name: ParkingCutIn_4
extends: ParkingCutIn
town: town05_parking
keypoints: [[345, 1.4], [205, 1.4]]
weather: 18
trigger: {from: route, s: 13}
parameters:
  direction: right
