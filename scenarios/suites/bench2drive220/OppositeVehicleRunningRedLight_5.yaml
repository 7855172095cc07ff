# OppositeVehicleRunningRedLight route 5 of 5: right turn at the signalised junction (400, 0) of town08_dos_wide, approaching N.
name: OppositeVehicleRunningRedLight_5
extends: OppositeVehicleRunningRedLight
town: town08_dos_wide
keypoints: [[410, -60], [445, -10]]
weather: 11
trigger: {from: route, s: 6}
parameters:
  direction: right
  crossing: 36
