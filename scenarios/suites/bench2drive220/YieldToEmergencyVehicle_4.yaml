# YieldToEmergencyVehicle route 4 of 5: an ambulance from behind on town01_grid.
name: YieldToEmergencyVehicle_4
extends: YieldToEmergencyVehicle
town: town01_grid
keypoints: [[20, 194.75], [120, 194.75]]
weather: 7
trigger: {from: route, s: 35}
parameters:
  distance: 26
