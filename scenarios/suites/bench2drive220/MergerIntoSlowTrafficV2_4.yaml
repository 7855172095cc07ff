# MergerIntoSlowTrafficV2 route 4 of 5: a slow flow enters from the on-ramp ahead of the ego.
name: MergerIntoSlowTrafficV2_4
extends: MergerIntoSlowTrafficV2
town: town07_highway
keypoints: [[516, -9.38], [660, -9.38]]
weather: 21
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 489.15
  start_actor_flow_y: -42.87
  end_actor_flow_x: 640
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 11
  source_dist_interval_max: 31
