# SignalizedJunctionLeftTurnEnterFlow route 2 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: SignalizedJunctionLeftTurnEnterFlow_2
extends: SignalizedJunctionLeftTurnEnterFlow
town: town08_dos_wide
keypoints: [[340, -2], [402, 45]]
weather: 10
trigger: {from: route, s: 6}
parameters:
  flow_speed: 10
  source_dist_interval_min: 19
  source_dist_interval_max: 27
  crossing: 36
