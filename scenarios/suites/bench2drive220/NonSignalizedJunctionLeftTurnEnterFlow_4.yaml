# NonSignalizedJunctionLeftTurnEnterFlow route 4 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching E.
name: NonSignalizedJunctionLeftTurnEnterFlow_4
extends: NonSignalizedJunctionLeftTurnEnterFlow
town: town02_stop_signs
keypoints: [[105, 148.25], [151.75, 185]]
weather: 18
trigger: {from: route, s: 6}
parameters:
  flow_speed: 9
  source_dist_interval_min: 18
  source_dist_interval_max: 27
