# VehicleTurningRoute route 2 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: VehicleTurningRoute_2
extends: VehicleTurningRoute
town: town08_dos_wide
keypoints: [[340, -2], [402, 45]]
weather: 3
trigger: {from: route, s: 5}
