# Bench2Drive AccidentTwoWays (catalogue A2).
name: AccidentTwoWays
type: AccidentTwoWays
description: "The Accident scene on a two-way road: pass in the opposite lane through oncoming traffic."
abilities: [overtaking]
parameters:
  distance: {default: 120, unit: m}
  direction: {default: right, unit: word}
  frequency_min: {default: 20, unit: m}   # <frequency from>: oncoming gap; B2D from 32-63
  frequency_max: {default: 100, unit: m}  # <frequency to>; B2D to 109-184
  flow_half_length: {default: 105, unit: m}  # Bench2Drive 1.5 v + 30 m at v = 50 km/h
actors:
  - {name: side_prop, kind: marker, model: warning_accident, spawn: {from: trigger, lateral: $lane_width, side: $direction, heading: 90}}
  - {name: police, kind: emergency, model: police, lights: on, spawn: {from: trigger, s: $distance, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
  - {name: crashed1, kind: vehicle, spawn: {from: trigger, s: $distance + 10, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
  - {name: crashed2, kind: vehicle, spawn: {from: trigger, s: $distance + 16, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
behaviour:
  parallel:
    - criterion: {wrong_direction: off}  # for the whole scenario, as Bench2Drive's SwitchWrongDirectionTest
    - background: {leave_space_in_front: $distance + 36}
    - sequence:
        - wait: {ego_near: {point: crashed1, distance: 50}, delay: 5}
        - background: {change_opposite_behavior: {active: false}}
        - actor_flow:
            source: {point: crashed2, s: $flow_half_length, lane: opposite}
            # The sink stops at the route's start (a dead end may come before L).
            sink: {from: trigger, s: $distance + 10 - $flow_half_length, stop_at_junction: true, lane: opposite}
            speed: 13.89
            gap: [$frequency_min, $frequency_max]
            brakes: true
end: {ego_passed: {point: crashed2, s: 50}}
timeout: 240
criteria: [scenario_timeout]
