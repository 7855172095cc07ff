# ConstructionObstacle route 5 of 5: construction site in the right lane of town01_grid.
name: ConstructionObstacle_5
extends: ConstructionObstacle
town: town01_grid
keypoints: [[205.25, 20], [205.25, 160]]
weather: 5
trigger: {from: route, s: 12}
parameters:
  distance: 43
  direction: right
  speed: 51
