# SignalizedJunctionLeftTurnEnterFlow route 5 of 5: left turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: SignalizedJunctionLeftTurnEnterFlow_5
extends: SignalizedJunctionLeftTurnEnterFlow
town: town01_grid
keypoints: [[155, 198.25], [201.75, 235]]
weather: 25
trigger: {from: route, s: 6}
parameters:
  flow_speed: 9
  source_dist_interval_min: 18
  source_dist_interval_max: 25
  crossing: 22
