# ParkedObstacle route 1 of 5: badly parked car in the right lane of town08_dos_wide.
name: ParkedObstacle_1
extends: ParkedObstacle
town: town08_dos_wide
keypoints: [[-380, -10], [-242, -10]]
weather: 15
trigger: {from: route, s: 11}
parameters:
  distance: 40
  direction: right
  speed: 44
