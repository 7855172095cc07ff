# VehicleTurningRoutePedestrian route 2 of 5: left turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: VehicleTurningRoutePedestrian_2
extends: VehicleTurningRoutePedestrian
town: town08_dos_wide
keypoints: [[60, 402], [-2, 355]]
weather: 11
trigger: {from: route, s: 6}
parameters:
  side: right
