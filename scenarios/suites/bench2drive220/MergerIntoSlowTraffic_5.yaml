# MergerIntoSlowTraffic route 5 of 5: merge from the acceleration lane into a slow flow before the lane drops.
name: MergerIntoSlowTraffic_5
extends: MergerIntoSlowTraffic
town: town07_highway
keypoints: [[505.6, -34.79], [760, -9.38]]
weather: 0
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 548
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 15
  source_dist_interval_max: 42
