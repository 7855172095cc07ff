# InterurbanActorFlow route 5 of 5: turn left off the rural road across a fast oncoming flow.
name: InterurbanActorFlow_5
extends: InterurbanActorFlow
town: town06_rural
keypoints: [[864.72, 235.25], [901.38, 360]]
weather: 9
trigger: {from: route, s: 6}
parameters:
  start_actor_flow_x: 1000
  start_actor_flow_y: 301.5
  end_actor_flow_x: 818.78
  end_actor_flow_y: 160.88
  flow_speed: 15
  source_dist_interval_min: 52
  source_dist_interval_max: 97
