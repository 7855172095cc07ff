# OppositeVehicleRunningRedLight route 2 of 5: straight turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: OppositeVehicleRunningRedLight_2
extends: OppositeVehicleRunningRedLight
town: town08_dos_wide
keypoints: [[410, 340], [410, 445]]
weather: 25
trigger: {from: route, s: 6}
parameters:
  direction: left
  crossing: 36
