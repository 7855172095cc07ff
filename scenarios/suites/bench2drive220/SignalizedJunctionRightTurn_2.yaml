# SignalizedJunctionRightTurn route 2 of 5: right turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: SignalizedJunctionRightTurn_2
extends: SignalizedJunctionRightTurn
town: town08_dos_wide
keypoints: [[60, 410], [10, 445]]
weather: 19
trigger: {from: route, s: 5}
parameters:
  flow_speed: 12
  source_dist_interval_min: 19
  source_dist_interval_max: 30
  crossing: 36
