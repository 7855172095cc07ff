# VehicleTurningRoute route 4 of 5: left turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: VehicleTurningRoute_4
extends: VehicleTurningRoute
town: town08_dos_wide
keypoints: [[402, 340], [355, 402]]
weather: 12
trigger: {from: route, s: 5}
