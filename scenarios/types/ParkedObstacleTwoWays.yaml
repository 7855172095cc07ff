# Bench2Drive ParkedObstacleTwoWays (catalogue A4).
name: ParkedObstacleTwoWays
type: ParkedObstacleTwoWays
description: "ParkedObstacle on a two-way road: pass in the opposite lane."
abilities: [overtaking]
parameters:
  distance: {default: 120, unit: m}
  direction: {default: right, unit: word}
  frequency_min: {default: 20, unit: m}   # <frequency from>: oncoming gap; B2D from 31-56
  frequency_max: {default: 100, unit: m}  # <frequency to>; B2D to 106-151
  flow_half_length: {default: 105, unit: m}  # Bench2Drive 1.5 v + 30 m at v = 50 km/h
actors:
  - {name: side_prop, kind: marker, model: warning_accident, spawn: {from: trigger, lateral: $lane_width, side: $direction, heading: 90}}
  - {name: parked, kind: vehicle, lights: on, spawn: {from: trigger, s: $distance, stop_at_junction: true, lateral: 0.35 * $lane_width, side: $direction}}
behaviour:
  parallel:
    - criterion: {wrong_direction: off}  # for the whole scenario, as Bench2Drive's SwitchWrongDirectionTest
    - background: {leave_space_in_front: $distance + 20}
    - sequence:
        - wait: {ego_near: {point: parked, distance: 50}, delay: 5}
        - background: {change_opposite_behavior: {active: false}}
        - actor_flow:
            source: {point: parked, s: $flow_half_length, lane: opposite}
            sink: {point: parked, s: -$flow_half_length, lane: opposite}
            speed: 13.89
            gap: [$frequency_min, $frequency_max]
            brakes: true
end: {ego_passed: {point: parked, s: 50}}
timeout: 240
criteria: [scenario_timeout]
