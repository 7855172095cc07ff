# MergerIntoSlowTrafficV2 route 1 of 5: a slow flow enters from the on-ramp ahead of the ego.
name: MergerIntoSlowTrafficV2_1
extends: MergerIntoSlowTrafficV2
town: town07_highway
keypoints: [[480, -9.38], [660, -9.38]]
weather: 6
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 472.7
  start_actor_flow_y: -50.94
  end_actor_flow_x: 640
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 12
  source_dist_interval_max: 34
