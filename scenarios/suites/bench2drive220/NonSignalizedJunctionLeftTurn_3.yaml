# NonSignalizedJunctionLeftTurn route 3 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching W.
name: NonSignalizedJunctionLeftTurn_3
extends: NonSignalizedJunctionLeftTurn
town: town02_stop_signs
keypoints: [[195, 151.75], [148.25, 115]]
weather: 5
trigger: {from: route, s: 4}
parameters:
  flow_speed: 10
  source_dist_interval_min: 23
  source_dist_interval_max: 28
