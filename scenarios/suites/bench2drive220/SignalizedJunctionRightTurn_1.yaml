# SignalizedJunctionRightTurn route 1 of 5: right turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: SignalizedJunctionRightTurn_1
extends: SignalizedJunctionRightTurn
town: town08_dos_wide
keypoints: [[340, -10], [390, -45]]
weather: 13
trigger: {from: route, s: 5}
parameters:
  flow_speed: 14
  source_dist_interval_min: 19
  source_dist_interval_max: 33
  crossing: 36
