# Bench2Drive ParkedObstacle (catalogue A3).
name: ParkedObstacle
type: ParkedObstacle
description: A badly parked car with hazard lights protrudes into the ego lane.
abilities: [overtaking]
parameters:
  distance: {default: 120, unit: m}
  direction: {default: right, unit: word}
  speed: {default: 60, unit: km/h}  # BA cap after the approach; B2D 40-59
actors:
  - {name: side_prop, kind: static, model: warning_accident, spawn: {from: trigger, lane: sidewalk, side: $direction, heading: 90}}
  - {name: parked, kind: vehicle, lights: on, spawn: {from: trigger, s: $distance, stop_at_junction: true, lateral: 0.35 * $lane_width, side: $direction}}
behaviour:
  parallel:
    - background: {leave_space_in_front: $distance + 20}
    - sequence:
        - wait: {ego_near: {point: parked, distance: 50}, delay: 5}
        - background: {set_max_speed: $speed}
end: {ego_passed: {point: parked, s: 50}}
timeout: 240
criteria: [scenario_timeout]
