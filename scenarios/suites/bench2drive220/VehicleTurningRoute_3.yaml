# VehicleTurningRoute route 3 of 5: right turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: VehicleTurningRoute_3
extends: VehicleTurningRoute
town: town08_dos_wide
keypoints: [[60, 410], [10, 445]]
weather: 8
trigger: {from: route, s: 5}
