# NonSignalizedJunctionLeftTurnEnterFlow route 3 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching N.
name: NonSignalizedJunctionLeftTurnEnterFlow_3
extends: NonSignalizedJunctionLeftTurnEnterFlow
town: town02_stop_signs
keypoints: [[301.75, 105], [265, 151.75]]
weather: 12
trigger: {from: route, s: 6}
parameters:
  flow_speed: 10
  source_dist_interval_min: 16
  source_dist_interval_max: 26
