# Bench2Drive CrossingBicycleFlow (catalogue C6): a stream of cyclists crosses the ego's turn.
name: CrossingBicycleFlow
type: CrossingBicycleFlow
description: Bicycles from start_actor_flow ride through the junction; the ego yields while turning.
abilities: [merging, traffic_signs]
parameters:
  start_actor_flow_x: {default: 0, unit: m}
  start_actor_flow_y: {default: 0, unit: m}
  flow_speed: {default: 10, unit: m/s}  # B2D 8-12
  source_dist_interval_min: {default: 20, unit: m}  # B2D 5-15
  source_dist_interval_max: {default: 50, unit: m}  # B2D 25-30
points:
  source: {at: [$start_actor_flow_x, $start_actor_flow_y]}
  # Only where no bike lane is within 10 m of the source: a bicycle flow rides the bike lanes
  # from there straight through the junction to 40 m past its exit (Bench2Drive computes the end).
  sink: {from: junction_exit, s: 40, lane: opposite}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, stop_entries: true}}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], kind: bicycle, prefill: true}
    - sequence:
        - traffic_lights: {ego: red, others: red, duration: 5}
        - traffic_lights: {ego: green, others: red}
end: {ego_left_junction: 1}
timeout: 240
criteria: [scenario_timeout]
