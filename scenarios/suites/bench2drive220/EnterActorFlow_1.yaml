# EnterActorFlow route 1 of 5: enter the highway into a dense flow.
name: EnterActorFlow_1
extends: EnterActorFlow
town: town07_highway
keypoints: [[483.66, -45.56], [760, -9.38]]
weather: 13
trigger: {from: route, s: 5}
parameters:
  start_actor_flow_x: 480
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 18
  source_dist_interval_min: 19
  source_dist_interval_max: 37
