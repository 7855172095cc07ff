# DynamicObjectCrossing route 2 of 5: a walker steps out from behind an advertisement on town01_grid.
name: DynamicObjectCrossing_2
extends: DynamicObjectCrossing
town: town01_grid
keypoints: [[205.25, 20], [205.25, 155]]
weather: 13
trigger: {from: route, s: 11}
parameters:
  distance: 44
  direction: right
  blocker_model: advertisement
  crossing_angle: 8
