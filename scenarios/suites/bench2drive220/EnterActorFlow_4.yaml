# EnterActorFlow route 4 of 5: enter the highway into a dense flow.
name: EnterActorFlow_4
extends: EnterActorFlow
town: town07_highway
keypoints: [[500.12, -37.48], [760, -9.38]]
weather: 2
trigger: {from: route, s: 5}
parameters:
  start_actor_flow_x: 516
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 15
  source_dist_interval_min: 20
  source_dist_interval_max: 33
