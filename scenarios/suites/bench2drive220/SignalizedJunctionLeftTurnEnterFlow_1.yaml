# SignalizedJunctionLeftTurnEnterFlow route 1 of 5: left turn at the signalised junction (0, 0) of town08_dos_wide, approaching S.
name: SignalizedJunctionLeftTurnEnterFlow_1
extends: SignalizedJunctionLeftTurnEnterFlow
town: town08_dos_wide
keypoints: [[-2, 60], [45, -2]]
weather: 6
trigger: {from: route, s: 6}
parameters:
  flow_speed: 8
  source_dist_interval_min: 19
  source_dist_interval_max: 26
  crossing: 36
