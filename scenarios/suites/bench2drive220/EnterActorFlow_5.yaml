# EnterActorFlow route 5 of 5: enter the highway into a dense flow.
name: EnterActorFlow_5
extends: EnterActorFlow
town: town07_highway
keypoints: [[505.6, -34.79], [760, -9.38]]
weather: 15
trigger: {from: route, s: 5}
parameters:
  start_actor_flow_x: 528
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 16
  source_dist_interval_min: 27
  source_dist_interval_max: 33
