# Bench2Drive EnterActorFlow (catalogue E7).
name: EnterActorFlow
type: EnterActorFlow
description: Enter a road carrying a dense flow that never yields; merge into a gap.
abilities: [merging, traffic_signs]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 12-19
  source_dist_interval_min: {default: 20, unit: m}  # B2D 17-30
  source_dist_interval_max: {default: 50, unit: m}  # B2D 30-39
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, extend_road_exit: 20}}
    - background: {switch_route_sources: false}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: true}
end: {ego_near: {point: sink, distance: 2}}
timeout: 240
criteria: [scenario_timeout]
