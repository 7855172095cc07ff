# VehicleTurningRoutePedestrian route 4 of 5: left turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: VehicleTurningRoutePedestrian_4
extends: VehicleTurningRoutePedestrian
town: town01_grid
keypoints: [[155, 198.25], [201.75, 235]]
weather: 21
trigger: {from: route, s: 6}
parameters:
  side: right
