# YieldToEmergencyVehicle route 5 of 5: an ambulance from behind on town08_dos_wide.
name: YieldToEmergencyVehicle_5
extends: YieldToEmergencyVehicle
town: town08_dos_wide
keypoints: [[-380, -10], [-280, -10]]
weather: 21
trigger: {from: route, s: 35}
parameters:
  distance: 27
