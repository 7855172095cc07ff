# YieldToEmergencyVehicle route 1 of 5: an ambulance from behind on town08_dos_wide.
name: YieldToEmergencyVehicle_1
extends: YieldToEmergencyVehicle
town: town08_dos_wide
keypoints: [[10, -380], [10, -280]]
weather: 19
trigger: {from: route, s: 35}
parameters:
  distance: 26
