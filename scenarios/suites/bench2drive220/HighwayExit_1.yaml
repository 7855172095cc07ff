# HighwayExit route 1 of 5: cross the flow in the right lane to take the off-ramp.
name: HighwayExit_1
extends: HighwayExit
town: town07_highway
keypoints: [[1450, -5.62], [1694.4, -34.79]]
weather: 15
trigger: {from: route, s: 2}
parameters:
  start_actor_flow_x: 1420
  start_actor_flow_y: -9.375
  end_actor_flow_x: 1590
  end_actor_flow_y: -9.375
  flow_speed: 15
  source_dist_interval_min: 14
  source_dist_interval_max: 43
