# ConstructionObstacle route 4 of 5: construction site in the right lane of town04_arterial.
name: ConstructionObstacle_4
extends: ConstructionObstacle
town: town04_arterial
keypoints: [[220, -5.25], [360, -5.25]]
weather: 26
trigger: {from: route, s: 12}
parameters:
  distance: 41
  direction: right
  speed: 51
