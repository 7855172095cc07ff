# MergerIntoSlowTraffic route 4 of 5: merge from the acceleration lane into a slow flow before the lane drops.
name: MergerIntoSlowTraffic_4
extends: MergerIntoSlowTraffic
town: town07_highway
keypoints: [[500.12, -37.48], [760, -9.38]]
weather: 12
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 536
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 9
  source_dist_interval_min: 15
  source_dist_interval_max: 34
