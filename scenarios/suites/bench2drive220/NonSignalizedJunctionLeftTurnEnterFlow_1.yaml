# NonSignalizedJunctionLeftTurnEnterFlow route 1 of 5: left turn at the unsignalised junction (300, 150) of town02_stop_signs, approaching S.
name: NonSignalizedJunctionLeftTurnEnterFlow_1
extends: NonSignalizedJunctionLeftTurnEnterFlow
town: town02_stop_signs
keypoints: [[298.25, 195], [335, 148.25]]
weather: 3
trigger: {from: route, s: 6}
parameters:
  flow_speed: 8
  source_dist_interval_min: 18
  source_dist_interval_max: 27
