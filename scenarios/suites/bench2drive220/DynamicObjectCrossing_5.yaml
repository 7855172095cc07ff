# DynamicObjectCrossing route 5 of 5: a walker steps out from behind an advertisement on town08_dos_wide.
name: DynamicObjectCrossing_5
extends: DynamicObjectCrossing
town: town08_dos_wide
keypoints: [[10, -380], [10, -245]]
weather: 2
trigger: {from: route, s: 11}
parameters:
  distance: 45
  direction: right
  blocker_model: advertisement
  crossing_angle: 5
