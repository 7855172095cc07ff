# Bench2Drive ConstructionObstacle (catalogue A5).
name: ConstructionObstacle
type: ConstructionObstacle
description: Sign, debris and a cone line close the ego lane; change lane and back.
abilities: [overtaking]
parameters:
  distance: {default: 100, unit: m}
  direction: {default: right, unit: word}
  speed: {default: 60, unit: km/h}  # BA cap after the approach; B2D 47-55
points:
  construction: {from: trigger, s: $distance}
actors:
  - {name: side_prop, kind: static, model: warning_construction, spawn: {from: trigger, lane: sidewalk, side: $direction}}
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
    - background: {remove_road_lane: route}
    - sequence:
        - wait: {ego_near: {point: construction, distance: 30}, delay: 5}
        - background: {set_max_speed: $speed}
end: {ego_passed: {point: construction, s: 50}}
timeout: 240
criteria: [scenario_timeout]
