# EnterActorFlow route 3 of 5: enter the highway into a dense flow.
name: EnterActorFlow_3
extends: EnterActorFlow
town: town07_highway
keypoints: [[494.63, -40.17], [760, -9.38]]
weather: 14
trigger: {from: route, s: 5}
parameters:
  start_actor_flow_x: 504
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 14
  source_dist_interval_min: 19
  source_dist_interval_max: 35
