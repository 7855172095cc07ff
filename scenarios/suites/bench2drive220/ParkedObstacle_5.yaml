# ParkedObstacle route 5 of 5: badly parked car in the right lane of town01_grid.
name: ParkedObstacle_5
extends: ParkedObstacle
town: town01_grid
keypoints: [[20, 194.75], [158, 194.75]]
weather: 12
trigger: {from: route, s: 11}
parameters:
  distance: 40
  direction: right
  speed: 50
