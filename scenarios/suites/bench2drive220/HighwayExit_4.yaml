# HighwayExit route 4 of 5: cross the flow in the right lane to take the off-ramp.
name: HighwayExit_4
extends: HighwayExit
town: town07_highway
keypoints: [[1486, -5.62], [1694.4, -34.79]]
weather: 5
trigger: {from: route, s: 2}
parameters:
  start_actor_flow_x: 1456
  start_actor_flow_y: -9.375
  end_actor_flow_x: 1590
  end_actor_flow_y: -9.375
  flow_speed: 13
  source_dist_interval_min: 19
  source_dist_interval_max: 42
