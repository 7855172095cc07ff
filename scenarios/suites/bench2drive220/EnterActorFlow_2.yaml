# EnterActorFlow route 2 of 5: enter the highway into a dense flow.
name: EnterActorFlow_2
extends: EnterActorFlow
town: town07_highway
keypoints: [[489.15, -42.87], [760, -9.38]]
weather: 1
trigger: {from: route, s: 5}
parameters:
  start_actor_flow_x: 492
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 13
  source_dist_interval_min: 19
  source_dist_interval_max: 33
