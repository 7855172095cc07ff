# NonSignalizedJunctionRightTurn route 3 of 5: right turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching E.
name: NonSignalizedJunctionRightTurn_3
extends: NonSignalizedJunctionRightTurn
town: town02_stop_signs
keypoints: [[105, 148.25], [148.25, 115]]
weather: 21
trigger: {from: route, s: 4}
parameters:
  flow_speed: 11
  source_dist_interval_min: 19
  source_dist_interval_max: 28
