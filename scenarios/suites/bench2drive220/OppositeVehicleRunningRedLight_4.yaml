# OppositeVehicleRunningRedLight route 4 of 5: right turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: OppositeVehicleRunningRedLight_4
extends: OppositeVehicleRunningRedLight
town: town08_dos_wide
keypoints: [[60, 10], [10, 45]]
weather: 7
trigger: {from: route, s: 6}
parameters:
  direction: right
  crossing: 36
