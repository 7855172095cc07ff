# SignalizedJunctionLeftTurn route 3 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: SignalizedJunctionLeftTurn_3
extends: SignalizedJunctionLeftTurn
town: town08_dos_wide
keypoints: [[340, -2], [402, 45]]
weather: 7
trigger: {from: route, s: 5}
parameters:
  flow_speed: 11
  source_dist_interval_min: 22
  source_dist_interval_max: 27
  crossing: 36
