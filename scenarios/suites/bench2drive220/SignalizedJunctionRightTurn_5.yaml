# SignalizedJunctionRightTurn route 5 of 5: right turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: SignalizedJunctionRightTurn_5
extends: SignalizedJunctionRightTurn
town: town08_dos_wide
keypoints: [[60, 10], [10, 45]]
weather: 6
trigger: {from: route, s: 5}
parameters:
  flow_speed: 12
  source_dist_interval_min: 23
  source_dist_interval_max: 35
  crossing: 36
