# MergerIntoSlowTrafficV2 route 2 of 5: a slow flow enters from the on-ramp ahead of the ego.
name: MergerIntoSlowTrafficV2_2
extends: MergerIntoSlowTrafficV2
town: town07_highway
keypoints: [[492, -9.38], [660, -9.38]]
weather: 20
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 478.18
  start_actor_flow_y: -48.25
  end_actor_flow_x: 640
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 11
  source_dist_interval_max: 32
