# MergerIntoSlowTrafficV2 route 5 of 5: a slow flow enters from the on-ramp ahead of the ego.
name: MergerIntoSlowTrafficV2_5
extends: MergerIntoSlowTrafficV2
town: town07_highway
keypoints: [[528, -9.38], [660, -9.38]]
weather: 8
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 494.63
  start_actor_flow_y: -40.17
  end_actor_flow_x: 640
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 13
  source_dist_interval_max: 31
