# DynamicObjectCrossing route 3 of 5: a walker steps out from behind an advertisement on town01_grid.
name: DynamicObjectCrossing_3
extends: DynamicObjectCrossing
town: town01_grid
keypoints: [[20, 194.75], [155, 194.75]]
weather: 1
trigger: {from: route, s: 11}
parameters:
  distance: 43
  direction: right
  blocker_model: advertisement
  crossing_angle: 3
