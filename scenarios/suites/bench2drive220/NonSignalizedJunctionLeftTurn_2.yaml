# NonSignalizedJunctionLeftTurn route 2 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching S.
name: NonSignalizedJunctionLeftTurn_2
extends: NonSignalizedJunctionLeftTurn
town: town02_stop_signs
keypoints: [[298.25, 195], [335, 148.25]]
weather: 0
trigger: {from: route, s: 4}
parameters:
  flow_speed: 9
  source_dist_interval_min: 17
  source_dist_interval_max: 27
