# CrossingBicycleFlow route 2 of 5: cyclists on the far-side bike lane of the arterial cross the ego's left turn at a1.
name: CrossingBicycleFlow_2
extends: CrossingBicycleFlow
town: town04_arterial
keypoints: [[245, 1.75], [198.38, -35]]
weather: 2
trigger: {from: route, s: 7}
parameters:
  start_actor_flow_x: 140
  start_actor_flow_y: -7.75
  flow_speed: 10
  source_dist_interval_min: 14
  source_dist_interval_max: 27
