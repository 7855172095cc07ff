# MergerIntoSlowTraffic route 3 of 5: merge from the acceleration lane into a slow flow before the lane drops.
name: MergerIntoSlowTraffic_3
extends: MergerIntoSlowTraffic
town: town07_highway
keypoints: [[494.63, -40.17], [760, -9.38]]
weather: 26
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 524
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 10
  source_dist_interval_min: 15
  source_dist_interval_max: 36
