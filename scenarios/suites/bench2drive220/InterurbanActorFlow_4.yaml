# InterurbanActorFlow route 4 of 5: turn left off the rural road across a fast oncoming flow.
name: InterurbanActorFlow_4
extends: InterurbanActorFlow
town: town06_rural
keypoints: [[860.75, 228.3], [901.38, 360]]
weather: 20
trigger: {from: route, s: 6}
parameters:
  start_actor_flow_x: 1000
  start_actor_flow_y: 301.5
  end_actor_flow_x: 818.78
  end_actor_flow_y: 160.88
  flow_speed: 16
  source_dist_interval_min: 47
  source_dist_interval_max: 94
