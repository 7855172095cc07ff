# VehicleTurningRoutePedestrian route 1 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: VehicleTurningRoutePedestrian_1
extends: VehicleTurningRoutePedestrian
town: town08_dos_wide
keypoints: [[340, -2], [402, 45]]
weather: 7
trigger: {from: route, s: 6}
parameters:
  side: right
