# Bench2Drive MergerIntoSlowTrafficV2 (catalogue F3).
name: MergerIntoSlowTrafficV2
type: MergerIntoSlowTrafficV2
description: "Highway entry with dedicated lanes: the slow flow enters from another road."
abilities: [merging]
parameters:
  start_actor_flow_x: {default: 0, unit: m}  # <start_actor_flow>, net frame
  start_actor_flow_y: {default: 0, unit: m}
  end_actor_flow_x: {default: 0, unit: m}    # <end_actor_flow>
  end_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 10
  source_dist_interval_min: {default: 20, unit: m}  # B2D 11-14
  source_dist_interval_max: {default: 50, unit: m}  # B2D 30-34
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  sink: {at: [$end_actor_flow_x, $end_actor_flow_y]}
behaviour:
  parallel:
    # extend_road_exit: (junction -> sink) + 20 m, catalogue F3 (the ramp joins at x = 600, the
    # sink is 40 m on).
    - background: {handle_junction: {clear_ego_entry: true, remove_entries: true, remove_exits: true, extend_road_exit: 60}}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: true}
end: {ego_near: {point: sink, distance: 2}}
timeout: 240
criteria: [scenario_timeout]
