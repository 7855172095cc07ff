# SignalizedJunctionLeftTurn route 5 of 5: left turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: SignalizedJunctionLeftTurn_5
extends: SignalizedJunctionLeftTurn
town: town08_dos_wide
keypoints: [[402, 340], [355, 402]]
weather: 15
trigger: {from: route, s: 5}
parameters:
  flow_speed: 10
  source_dist_interval_min: 23
  source_dist_interval_max: 26
  crossing: 36
