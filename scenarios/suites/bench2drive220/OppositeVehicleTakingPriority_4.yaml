# OppositeVehicleTakingPriority route 4 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching S.
name: OppositeVehicleTakingPriority_4
extends: OppositeVehicleTakingPriority
town: town02_stop_signs
keypoints: [[148.25, 195], [185, 148.25]]
weather: 14
trigger: {from: route, s: 5}
parameters:
  direction: right
