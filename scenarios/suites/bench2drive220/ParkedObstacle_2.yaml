# ParkedObstacle route 2 of 5: badly parked car in the right lane of town08_dos_wide.
name: ParkedObstacle_2
extends: ParkedObstacle
town: town08_dos_wide
keypoints: [[10, -380], [10, -242]]
weather: 22
trigger: {from: route, s: 11}
parameters:
  distance: 41
  direction: right
  speed: 52
