# CrossingBicycleFlow route 3 of 5: cyclists on the arterial's bike lane cross the ego's left turn at a1.
name: CrossingBicycleFlow_3
extends: CrossingBicycleFlow
town: town04_arterial
keypoints: [[201.62, -45], [165, 1.75]]
weather: 10
trigger: {from: route, s: 7}
parameters:
  start_actor_flow_x: 280
  start_actor_flow_y: 8.0
  flow_speed: 9
  source_dist_interval_min: 10
  source_dist_interval_max: 30
