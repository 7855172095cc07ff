# StaticCutIn route 2 of 5: a car of a queue in the right lane cuts into the left lane on town01_grid.
name: StaticCutIn_2
extends: StaticCutIn
town: town01_grid
keypoints: [[20, 198.25], [158, 198.25]]
weather: 8
trigger: {from: route, s: 12}
parameters:
  distance: 40
  direction: right
