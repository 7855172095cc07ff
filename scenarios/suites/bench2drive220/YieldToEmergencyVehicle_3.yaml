# YieldToEmergencyVehicle route 3 of 5: an ambulance from behind on town01_grid.
name: YieldToEmergencyVehicle_3
extends: YieldToEmergencyVehicle
town: town01_grid
keypoints: [[205.25, 20], [205.25, 120]]
weather: 20
trigger: {from: route, s: 35}
parameters:
  distance: 28
