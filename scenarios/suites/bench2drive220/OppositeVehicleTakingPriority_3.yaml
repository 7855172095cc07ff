# OppositeVehicleTakingPriority route 3 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching W.
name: OppositeVehicleTakingPriority_3
extends: OppositeVehicleTakingPriority
town: town02_stop_signs
keypoints: [[345, 151.75], [298.25, 115]]
weather: 10
trigger: {from: route, s: 5}
parameters:
  direction: right
