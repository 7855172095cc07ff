# HazardAtSideLane route 2 of 5: two cyclists in the right lane of town04_arterial.
name: HazardAtSideLane_2
extends: HazardAtSideLane
town: town04_arterial
keypoints: [[220, -5.25], [360, -5.25]]
weather: 3
trigger: {from: route, s: 12}
parameters:
  distance: 41
  speed: 54
  bicycle_speed: 9
  bicycle_drive_distance: 73
