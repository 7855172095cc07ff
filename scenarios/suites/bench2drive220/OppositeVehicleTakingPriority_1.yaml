# OppositeVehicleTakingPriority route 1 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching N.
name: OppositeVehicleTakingPriority_1
extends: OppositeVehicleTakingPriority
town: town02_stop_signs
keypoints: [[301.75, 105], [265, 151.75]]
weather: 1
trigger: {from: route, s: 5}
parameters:
  direction: right
