# SignalizedJunctionLeftTurnEnterFlow route 3 of 5: left turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: SignalizedJunctionLeftTurnEnterFlow_3
extends: SignalizedJunctionLeftTurnEnterFlow
town: town08_dos_wide
keypoints: [[60, 402], [-2, 355]]
weather: 14
trigger: {from: route, s: 6}
parameters:
  flow_speed: 10
  source_dist_interval_min: 18
  source_dist_interval_max: 30
  crossing: 36
