# NonSignalizedJunctionLeftTurn route 4 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching N.
name: NonSignalizedJunctionLeftTurn_4
extends: NonSignalizedJunctionLeftTurn
town: town02_stop_signs
keypoints: [[301.75, 105], [265, 151.75]]
weather: 9
trigger: {from: route, s: 4}
parameters:
  flow_speed: 9
  source_dist_interval_min: 24
  source_dist_interval_max: 26
