# StaticCutIn route 1 of 5: a car of a queue in the right lane cuts into the left lane on town01_grid.
name: StaticCutIn_1
extends: StaticCutIn
town: town01_grid
keypoints: [[201.75, 20], [201.75, 158]]
weather: 21
trigger: {from: route, s: 12}
parameters:
  distance: 41
  direction: right
