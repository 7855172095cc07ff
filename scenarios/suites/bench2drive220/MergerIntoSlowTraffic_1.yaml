# MergerIntoSlowTraffic route 1 of 5: merge from the acceleration lane into a slow flow before the lane drops.
name: MergerIntoSlowTraffic_1
extends: MergerIntoSlowTraffic
town: town07_highway
keypoints: [[483.66, -45.56], [760, -9.38]]
weather: 25
trigger: {from: route, s: 4}
parameters:
  start_actor_flow_x: 500
  start_actor_flow_y: -9.375
  end_actor_flow_x: 740
  end_actor_flow_y: -9.375
  flow_speed: 9
  source_dist_interval_min: 14
  source_dist_interval_max: 39
