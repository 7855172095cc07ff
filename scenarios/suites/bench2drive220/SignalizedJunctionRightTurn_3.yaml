# SignalizedJunctionRightTurn route 3 of 5: right turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: SignalizedJunctionRightTurn_3
extends: SignalizedJunctionRightTurn
town: town08_dos_wide
keypoints: [[410, 340], [445, 390]]
weather: 23
trigger: {from: route, s: 5}
parameters:
  flow_speed: 14
  source_dist_interval_min: 22
  source_dist_interval_max: 31
  crossing: 36
