# Bench2Drive MergerIntoSlowTraffic (catalogue F2).
name: MergerIntoSlowTraffic
type: MergerIntoSlowTraffic
description: Merge from an entry lane into slow, dense traffic before the lane ends.
abilities: [merging]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 9-10
  source_dist_interval_min: {default: 20, unit: m}  # B2D 14-16
  source_dist_interval_max: {default: 50, unit: m}  # B2D 33-42
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
behaviour:
  parallel:
    # extend_road_exit: (junction -> sink) + 20 m, catalogue F2 (the ramp joins at x = 600, the
    # sink is at x = 740).
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, extend_road_exit: 160}}
    - background: {switch_route_sources: false}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: true}
end: {ego_near: {point: sink, distance: 2}}
timeout: 240
criteria: [scenario_timeout]
