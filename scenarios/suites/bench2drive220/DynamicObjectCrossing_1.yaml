# DynamicObjectCrossing route 1 of 5: a walker steps out from behind an advertisement on town04_arterial.
name: DynamicObjectCrossing_1
extends: DynamicObjectCrossing
town: town04_arterial
keypoints: [[220, -5.25], [355, -5.25]]
weather: 0
trigger: {from: route, s: 11}
parameters:
  distance: 41
  direction: right
  blocker_model: advertisement
  crossing_angle: 10
