# SignalizedJunctionLeftTurn route 2 of 5: left turn at the signalised junction (0, 0) of town08_dos_wide, approaching S.
name: SignalizedJunctionLeftTurn_2
extends: SignalizedJunctionLeftTurn
town: town08_dos_wide
keypoints: [[-2, 60], [45, -2]]
weather: 2
trigger: {from: route, s: 5}
parameters:
  flow_speed: 10
  source_dist_interval_min: 24
  source_dist_interval_max: 25
  crossing: 36
