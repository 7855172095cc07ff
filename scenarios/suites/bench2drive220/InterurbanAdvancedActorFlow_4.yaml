# InterurbanAdvancedActorFlow route 4 of 5: from the farm road, cross the westbound flow and merge into the eastbound one.
name: InterurbanAdvancedActorFlow_4
extends: InterurbanAdvancedActorFlow
town: town06_rural
keypoints: [[898.62, 348], [1010, 298.5]]
weather: 1
trigger: {from: route, s: 7}
parameters:
  start_actor_flow_x: 1000
  start_actor_flow_y: 301.5
  end_actor_flow_x: 818.78
  end_actor_flow_y: 160.88
  flow_speed: 17
  source_dist_interval_min: 37
  source_dist_interval_max: 90
