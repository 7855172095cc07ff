# ParkingCutIn route 3 of 5: a parked car pulls out on town05_parking.
name: ParkingCutIn_3
extends: ParkingCutIn
town: town05_parking
keypoints: [[15, 181.4], [155, 181.4]]
weather: 11
trigger: {from: route, s: 13}
parameters:
  direction: right
