# NonSignalizedJunctionLeftTurn route 5 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching E.
name: NonSignalizedJunctionLeftTurn_5
extends: NonSignalizedJunctionLeftTurn
town: town02_stop_signs
keypoints: [[105, 148.25], [151.75, 185]]
weather: 13
trigger: {from: route, s: 4}
parameters:
  flow_speed: 9
  source_dist_interval_min: 15
  source_dist_interval_max: 25
