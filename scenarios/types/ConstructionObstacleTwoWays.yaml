# Bench2Drive ConstructionObstacleTwoWays (catalogue A5 + A6): a construction site closes the
# ego lane of a two-way road; pass in the opposite lane through oncoming traffic.
name: ConstructionObstacleTwoWays
type: ConstructionObstacleTwoWays
description: Sign, debris and a cone line close the ego lane; oncoming flow in the opposite lane.
abilities: [overtaking]
parameters:
  distance: {default: 100, unit: m}       # B2D 40-45
  direction: {default: right, unit: word}
  frequency_min: {default: 20, unit: m}   # <frequency from>: oncoming gap; B2D 43-70
  frequency_max: {default: 100, unit: m}  # <frequency to>; B2D 129-200
  flow_half_length: {default: 105, unit: m}  # Bench2Drive 1.5 v + 30 m, v = 50 km/h
points:
  construction: {from: trigger, s: $distance}
actors:
  - {name: side_prop, kind: marker, model: warning_construction, spawn: {from: trigger, lateral: $lane_width, side: $direction}}
  - {name: sign, kind: static, model: warning_sign, appear: trigger, spawn: {point: construction, s: -5}}
  - {name: debris, kind: static, model: debris, appear: trigger, spawn: {point: construction, s: 2}}
  - {name: cone1, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 2, lateral: -0.425 * 3.5, side: $direction}}
  - {name: cone2, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 4, lateral: -0.425 * 3.5, side: $direction}}
  - {name: cone3, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 6, lateral: -0.425 * 3.5, side: $direction}}
  - {name: cone4, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 8, lateral: -0.425 * 3.5, side: $direction}}
  - {name: cone5, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 8, lateral: -0.425 * 3.5 + 1, side: $direction}}
  - {name: cone6, kind: static, model: cone, appear: trigger, spawn: {point: construction, s: 8, lateral: -0.425 * 3.5 + 2, side: $direction}}
behaviour:
  parallel:
    - criterion: {wrong_direction: off}  # for the whole scenario, as Bench2Drive's SwitchWrongDirectionTest
    - background: {remove_road_lane: route}
    - sequence:
        - wait: {ego_near: {point: construction, distance: 30}, delay: 5}
        - background: {change_opposite_behavior: {active: false}}
        - actor_flow:
            # Bench2Drive's L = 1.5 v + 30 m either side of C. The source is measured along the
            # road, not the route, so it lies beyond the route's end as in Bench2Drive; the sink
            # stops at the route's start (a dead end may come before L).
            source: {point: construction, s: $flow_half_length, lane: opposite}
            sink: {from: trigger, s: $distance - $flow_half_length, stop_at_junction: true, lane: opposite}
            speed: 13.89
            gap: [$frequency_min, $frequency_max]
            brakes: true
end: {ego_passed: {point: construction, s: 50}}
timeout: 240
criteria: [scenario_timeout]
