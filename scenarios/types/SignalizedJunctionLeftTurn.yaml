# Bench2Drive SignalizedJunctionLeftTurn (catalogue E1): left turn across an oncoming
# flow on a permissive green (5 s red first).
name: SignalizedJunctionLeftTurn
type: SignalizedJunctionLeftTurn
description: Oncoming cars go straight through the junction at flow_speed; turn left through a gap.
abilities: [merging, traffic_signs]
parameters:
  flow_speed: {default: 20, unit: m/s}            # B2D 9-11
  source_dist_interval_min: {default: 25, unit: m}  # B2D 15-24
  source_dist_interval_max: {default: 50, unit: m}  # B2D 25-30
  crossing: {default: 22, unit: m}  # straight across the junction, entry to the far side
points:
  entry: {from: junction_entry}
  source: {point: entry, s: $crossing + 4 * $flow_speed, lane: opposite_any}
  sink: {from: junction_entry, s: -2.5 * $flow_speed, lane: opposite_any}
background:
  - change_opposite_behavior: {active: false}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, remove_exits: true, extend_road_exit: 2 + 20}}
    - sequence:
        - traffic_lights: {ego: red, others: red, source: source, source_state: green, duration: 5}
        - traffic_lights: {ego: green, others: red, source: source, source_state: green}
    - actor_flow: {source: source, sink: sink, speed: $flow_speed, gap: [$source_dist_interval_min, $source_dist_interval_max]}
end: {ego_passed: {from: junction_exit, s: 10}}
timeout: 240
criteria: [scenario_timeout]
