# NonSignalizedJunctionLeftTurnEnterFlow route 2 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching W.
name: NonSignalizedJunctionLeftTurnEnterFlow_2
extends: NonSignalizedJunctionLeftTurnEnterFlow
town: town02_stop_signs
keypoints: [[195, 151.75], [148.25, 115]]
weather: 8
trigger: {from: route, s: 6}
parameters:
  flow_speed: 10
  source_dist_interval_min: 17
  source_dist_interval_max: 26
