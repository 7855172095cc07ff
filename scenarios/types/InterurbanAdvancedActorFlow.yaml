# Bench2Drive InterurbanAdvancedActorFlow (catalogue E9).
name: InterurbanAdvancedActorFlow
type: InterurbanAdvancedActorFlow
description: "Join an interurban road: cross flow 1, then merge into flow 2 running the other way."
abilities: [merging]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 16-18
  source_dist_interval_min: {default: 20, unit: m}  # B2D 36-42
  source_dist_interval_max: {default: 50, unit: m}  # B2D 84-94
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
  source2: {point: sink, lane: opposite}
  sink2: {point: source, lane: opposite}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, remove_exits: true}}
    - background: {switch_route_sources: false}
    - background: {change_opposite_behavior: {active: false}}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: false}
    - actor_flow: {source: source2, sink: sink2, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max]}
end: {ego_passed: sink2}
timeout: 240
criteria: [scenario_timeout]
