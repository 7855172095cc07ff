# ParkedObstacle route 3 of 5: badly parked car in the right lane of town04_arterial.
name: ParkedObstacle_3
extends: ParkedObstacle
town: town04_arterial
keypoints: [[220, -5.25], [358, -5.25]]
weather: 1
trigger: {from: route, s: 11}
parameters:
  distance: 43
  direction: right
  speed: 58
