# SignalizedJunctionRightTurn route 4 of 5: right turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: SignalizedJunctionRightTurn_4
extends: SignalizedJunctionRightTurn
town: town01_grid
keypoints: [[155, 194.75], [194.75, 165]]
weather: 1
trigger: {from: route, s: 5}
parameters:
  flow_speed: 11
  source_dist_interval_min: 22
  source_dist_interval_max: 27
  crossing: 22
