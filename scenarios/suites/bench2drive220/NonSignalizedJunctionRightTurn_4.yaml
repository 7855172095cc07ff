# NonSignalizedJunctionRightTurn route 4 of 5: right turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching W.
name: NonSignalizedJunctionRightTurn_4
extends: NonSignalizedJunctionRightTurn
town: town02_stop_signs
keypoints: [[345, 151.75], [301.75, 185]]
weather: 26
trigger: {from: route, s: 4}
parameters:
  flow_speed: 9
  source_dist_interval_min: 20
  source_dist_interval_max: 28
