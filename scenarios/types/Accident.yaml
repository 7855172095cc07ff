# Bench2Drive Accident (catalogue A1).
name: Accident
type: Accident
description: A police car and two crashed cars partially block the ego lane; change lane to pass.
abilities: [overtaking]
parameters:
  distance: {default: 120, unit: m}
  direction: {default: right, unit: word}
  speed: {default: 60, unit: km/h}  # BA cap after the approach; B2D 53-57
actors:
  - {name: side_prop, kind: static, model: warning_accident, spawn: {from: trigger, lane: sidewalk, side: $direction, heading: 90}}
  - {name: police, kind: emergency, model: police, lights: on, spawn: {from: trigger, s: $distance, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
  - {name: crashed1, kind: vehicle, spawn: {from: trigger, s: $distance + 10, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
  - {name: crashed2, kind: vehicle, spawn: {from: trigger, s: $distance + 16, stop_at_junction: true, lateral: 0.3 * $lane_width, side: $direction}}
behaviour:
  parallel:
    - background: {leave_space_in_front: $distance + 36}
    - sequence:
        - wait: {ego_near: {point: crashed1, distance: 50}, delay: 5}
        - background: {set_max_speed: $speed}
end: {ego_passed: {point: crashed2, s: 50}}
timeout: 240
criteria: [scenario_timeout]
