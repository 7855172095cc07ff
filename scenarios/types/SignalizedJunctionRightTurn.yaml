# Bench2Drive SignalizedJunctionRightTurn (catalogue E3): right turn merging into traffic from the left.
name: SignalizedJunctionRightTurn
type: SignalizedJunctionRightTurn
description: A pre-filled flow from the left approach goes straight into the ego's target road; turn right into a gap.
abilities: [merging, traffic_signs]
parameters:
  flow_speed: {default: 20, unit: m/s}  # B2D 10-14
  source_dist_interval_min: {default: 25, unit: m}  # B2D 19-24
  source_dist_interval_max: {default: 50, unit: m}  # B2D 26-38
  crossing: {default: 22, unit: m}
points:
  entry: {from: junction_entry}
  source: {point: entry, s: $crossing / 2, lateral: -($crossing / 2 + 5 * $flow_speed), heading: -90}
  sink: {from: junction_exit, s: 3 * $flow_speed}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, extend_road_exit: 22}}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max], prefill: true}
    - sequence:
        - traffic_lights: {ego: red, others: red, source: source, source_state: green, duration: 5}
        - traffic_lights: {ego: green, others: red, source: source, source_state: green}
end: {ego_passed: {from: junction_exit, s: 10}}
timeout: 240
criteria: [scenario_timeout]
