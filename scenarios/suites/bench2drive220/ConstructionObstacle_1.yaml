# ConstructionObstacle route 1 of 5: construction site in the right lane of town01_grid.
name: ConstructionObstacle_1
extends: ConstructionObstacle
town: town01_grid
keypoints: [[20, 194.75], [160, 194.75]]
weather: 8
trigger: {from: route, s: 12}
parameters:
  distance: 43
  direction: right
  speed: 54
