# OppositeVehicleTakingPriority route 2 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching E.
name: OppositeVehicleTakingPriority_2
extends: OppositeVehicleTakingPriority
town: town02_stop_signs
keypoints: [[105, 148.25], [151.75, 185]]
weather: 6
trigger: {from: route, s: 5}
parameters:
  direction: right
