# VehicleTurningRoute route 5 of 5: left turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: VehicleTurningRoute_5
extends: VehicleTurningRoute
town: town01_grid
keypoints: [[155, 198.25], [201.75, 235]]
weather: 18
trigger: {from: route, s: 5}
