# YieldToEmergencyVehicle route 2 of 5: an ambulance from behind on town04_arterial.
name: YieldToEmergencyVehicle_2
extends: YieldToEmergencyVehicle
town: town04_arterial
keypoints: [[220, -5.25], [320, -5.25]]
weather: 6
trigger: {from: route, s: 35}
parameters:
  distance: 27
