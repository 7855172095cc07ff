# InterurbanActorFlow route 3 of 5: turn left off the rural road across a fast oncoming flow.
name: InterurbanActorFlow_3
extends: InterurbanActorFlow
town: town06_rural
keypoints: [[856.79, 221.36], [901.38, 360]]
weather: 3
trigger: {from: route, s: 6}
parameters:
  start_actor_flow_x: 1000
  start_actor_flow_y: 301.5
  end_actor_flow_x: 818.78
  end_actor_flow_y: 160.88
  flow_speed: 15
  source_dist_interval_min: 51
  source_dist_interval_max: 85
