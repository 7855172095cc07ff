# NonSignalizedJunctionRightTurn route 2 of 5: right turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching N.
name: NonSignalizedJunctionRightTurn_2
extends: NonSignalizedJunctionRightTurn
town: town02_stop_signs
keypoints: [[301.75, 105], [335, 148.25]]
weather: 15
trigger: {from: route, s: 4}
parameters:
  flow_speed: 10
  source_dist_interval_min: 19
  source_dist_interval_max: 26
