# Bench2Drive InterurbanActorFlow (catalogue E8).
name: InterurbanActorFlow
type: InterurbanActorFlow
description: Leave an interurban road with a left turn across a fast flow.
abilities: [merging]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 15-16
  source_dist_interval_min: {default: 20, unit: m}  # B2D 42-53
  source_dist_interval_max: {default: 50, unit: m}  # B2D 78-98
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
behaviour:
  parallel:
    - background: {handle_junction: {clear_ego_entry: true, remove_entries: true}}
    - background: {change_opposite_behavior: {active: false}}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: false}
end: {ego_left_junction: 1}
timeout: 240
criteria: [scenario_timeout]
