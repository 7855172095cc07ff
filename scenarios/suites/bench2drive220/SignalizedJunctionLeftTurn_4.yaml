# SignalizedJunctionLeftTurn route 4 of 5: left turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: SignalizedJunctionLeftTurn_4
extends: SignalizedJunctionLeftTurn
town: town08_dos_wide
keypoints: [[60, 402], [-2, 355]]
weather: 11
trigger: {from: route, s: 5}
parameters:
  flow_speed: 9
  source_dist_interval_min: 21
  source_dist_interval_max: 27
  crossing: 36
