# OppositeVehicleRunningRedLight route 3 of 5: straight turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: OppositeVehicleRunningRedLight_3
extends: OppositeVehicleRunningRedLight
town: town01_grid
keypoints: [[155, 194.75], [235, 194.75]]
weather: 2
trigger: {from: route, s: 6}
parameters:
  direction: left
  crossing: 22
