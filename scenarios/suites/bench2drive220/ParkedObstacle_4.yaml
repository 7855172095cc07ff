# ParkedObstacle route 4 of 5: badly parked car in the right lane of town01_grid.
name: ParkedObstacle_4
extends: ParkedObstacle
town: town01_grid
keypoints: [[205.25, 20], [205.25, 158]]
weather: 7
trigger: {from: route, s: 11}
parameters:
  distance: 43
  direction: right
  speed: 53
