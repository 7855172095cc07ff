# SignalizedJunctionLeftTurnEnterFlow route 4 of 5: left turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: SignalizedJunctionLeftTurnEnterFlow_4
extends: SignalizedJunctionLeftTurnEnterFlow
town: town08_dos_wide
keypoints: [[402, 340], [355, 402]]
weather: 20
trigger: {from: route, s: 6}
parameters:
  flow_speed: 9
  source_dist_interval_min: 18
  source_dist_interval_max: 26
  crossing: 36
