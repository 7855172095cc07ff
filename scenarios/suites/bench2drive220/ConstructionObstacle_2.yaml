# ConstructionObstacle route 2 of 5: construction site in the right lane of town08_dos_wide.
name: ConstructionObstacle_2
extends: ConstructionObstacle
town: town08_dos_wide
keypoints: [[-380, -10], [-240, -10]]
weather: 13
trigger: {from: route, s: 12}
parameters:
  distance: 44
  direction: right
  speed: 52
