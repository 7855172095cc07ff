# NonSignalizedJunctionLeftTurn route 1 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching N.
name: NonSignalizedJunctionLeftTurn_1
extends: NonSignalizedJunctionLeftTurn
town: town02_stop_signs
keypoints: [[151.75, 105], [115, 151.75]]
weather: 22
trigger: {from: route, s: 4}
parameters:
  flow_speed: 11
  source_dist_interval_min: 19
  source_dist_interval_max: 29
