# VehicleTurningRoutePedestrian route 5 of 5: left turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: VehicleTurningRoutePedestrian_5
extends: VehicleTurningRoutePedestrian
town: town08_dos_wide
keypoints: [[60, 2], [-2, -45]]
weather: 26
trigger: {from: route, s: 6}
parameters:
  side: right
