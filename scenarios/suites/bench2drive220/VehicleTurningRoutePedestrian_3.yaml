# VehicleTurningRoutePedestrian route 3 of 5: right turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: VehicleTurningRoutePedestrian_3
extends: VehicleTurningRoutePedestrian
town: town08_dos_wide
keypoints: [[410, 340], [445, 390]]
weather: 15
trigger: {from: route, s: 6}
parameters:
  side: left
