# NonSignalizedJunctionLeftTurnEnterFlow route 5 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching W.
name: NonSignalizedJunctionLeftTurnEnterFlow_5
extends: NonSignalizedJunctionLeftTurnEnterFlow
town: town02_stop_signs
keypoints: [[345, 151.75], [298.25, 115]]
weather: 22
trigger: {from: route, s: 6}
parameters:
  flow_speed: 8
  source_dist_interval_min: 15
  source_dist_interval_max: 27
