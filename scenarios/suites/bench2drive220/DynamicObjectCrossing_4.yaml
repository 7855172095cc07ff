# DynamicObjectCrossing route 4 of 5: a walker steps out from behind an advertisement on town08_dos_wide.
name: DynamicObjectCrossing_4
extends: DynamicObjectCrossing
town: town08_dos_wide
keypoints: [[-380, -10], [-245, -10]]
weather: 14
trigger: {from: route, s: 11}
parameters:
  distance: 49
  direction: right
  blocker_model: advertisement
  crossing_angle: 6
