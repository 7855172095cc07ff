# OppositeVehicleTakingPriority route 5 of 5: right turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching E.
name: OppositeVehicleTakingPriority_5
extends: OppositeVehicleTakingPriority
town: town02_stop_signs
keypoints: [[255, 148.25], [298.25, 115]]
weather: 20
trigger: {from: route, s: 5}
parameters:
  direction: left
