# VehicleTurningRoute route 1 of 5: left turn at the signalised junction (0, 0) of town08_dos_wide, approaching S.
name: VehicleTurningRoute_1
extends: VehicleTurningRoute
town: town08_dos_wide
keypoints: [[-2, 60], [45, -2]]
weather: 26
trigger: {from: route, s: 5}
