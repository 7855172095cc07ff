# NonSignalizedJunctionRightTurn route 1 of 5: right turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching W.
name: NonSignalizedJunctionRightTurn_1
extends: NonSignalizedJunctionRightTurn
town: town02_stop_signs
keypoints: [[195, 151.75], [151.75, 185]]
weather: 11
trigger: {from: route, s: 4}
parameters:
  flow_speed: 9
  source_dist_interval_min: 19
  source_dist_interval_max: 29
