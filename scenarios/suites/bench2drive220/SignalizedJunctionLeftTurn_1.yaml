# SignalizedJunctionLeftTurn route 1 of 5: left turn at the signalised junction (200, 200) of town01_grid, approaching N.
name: SignalizedJunctionLeftTurn_1
extends: SignalizedJunctionLeftTurn
town: town01_grid
keypoints: [[201.75, 155], [165, 201.75]]
weather: 25
trigger: {from: route, s: 5}
parameters:
  flow_speed: 10
  source_dist_interval_min: 20
  source_dist_interval_max: 27
  crossing: 22
