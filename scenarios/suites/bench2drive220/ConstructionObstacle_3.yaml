# ConstructionObstacle route 3 of 5: construction site in the right lane of town08_dos_wide.
name: ConstructionObstacle_3
extends: ConstructionObstacle
town: town08_dos_wide
keypoints: [[10, -380], [10, -240]]
weather: 20
trigger: {from: route, s: 12}
parameters:
  distance: 41
  direction: right
  speed: 49
