# CrossingBicycleFlow route 5 of 5: cyclists on the far-side bike lane of the arterial cross the ego's left turn at a1.
name: CrossingBicycleFlow_5
extends: CrossingBicycleFlow
town: town04_arterial
keypoints: [[155, -1.75], [201.62, 35]]
weather: 0
trigger: {from: route, s: 7}
parameters:
  start_actor_flow_x: 250
  start_actor_flow_y: 7.75
  flow_speed: 11
  source_dist_interval_min: 14
  source_dist_interval_max: 27
