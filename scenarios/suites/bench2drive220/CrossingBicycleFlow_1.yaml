# CrossingBicycleFlow route 1 of 5: cyclists on the arterial's bike lane cross the ego's left turn at a1.
name: CrossingBicycleFlow_1
extends: CrossingBicycleFlow
town: town04_arterial
keypoints: [[201.62, -45], [165, 1.75]]
weather: 21
trigger: {from: route, s: 7}
parameters:
  start_actor_flow_x: 260
  start_actor_flow_y: 8.0
  flow_speed: 11
  source_dist_interval_min: 11
  source_dist_interval_max: 28
