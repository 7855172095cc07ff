# NonSignalizedJunctionRightTurn route 5 of 5: right turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching S.
name: NonSignalizedJunctionRightTurn_5
extends: NonSignalizedJunctionRightTurn
town: town02_stop_signs
keypoints: [[148.25, 195], [115, 151.75]]
weather: 3
trigger: {from: route, s: 4}
parameters:
  flow_speed: 11
  source_dist_interval_min: 22
  source_dist_interval_max: 27
