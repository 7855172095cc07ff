# OppositeVehicleRunningRedLight route 1 of 5: left turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: OppositeVehicleRunningRedLight_1
extends: OppositeVehicleRunningRedLight
town: town08_dos_wide
keypoints: [[60, 402], [-2, 355]]
weather: 20
trigger: {from: route, s: 6}
parameters:
  direction: left
  crossing: 36
