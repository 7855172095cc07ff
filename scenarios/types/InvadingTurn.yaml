# Bench2Drive InvadingTurn (catalogue A10): oncoming cars drift over the centre line.
name: InvadingTurn
type: InvadingTurn
description: Cones in the opposite lane push oncoming cars offset m over the centre line; keep right.
abilities: [give_way]
parameters:
  distance: {default: 100, unit: m}  # B2D 50-60
  offset: {default: 0.25, unit: m}   # B2D 0.18-0.34
points:
  flow_source: {from: trigger, s: $distance + 30, lane: opposite}
  flow_sink: {from: trigger, lane: opposite}
actors:
  - {name: cone1, kind: static, model: cone, appear: trigger, spawn: {point: flow_source, s: 15, lateral: 0.4 * $lane_width}}
  - {name: cone2, kind: static, model: cone, appear: trigger, spawn: {point: flow_source, s: 20, lateral: 0.4 * $lane_width}}
  - {name: cone3, kind: static, model: cone, appear: trigger, spawn: {point: flow_source, s: 25, lateral: 0.4 * $lane_width}}
  - {name: cone4, kind: static, model: cone, appear: trigger, spawn: {point: flow_source, s: 30, lateral: 0.4 * $lane_width}}
background:
  - remove_road_lane: route
  - change_opposite_behavior: {active: false}
behaviour:
  actor_flow: {source: flow_source, sink: flow_sink, speed: 13.89, gap: [40, 40], brakes: true, lateral: -($offset + 1.75 - 0.7)}
end: {ego_passed: {from: trigger, s: $distance + 30}}
timeout: 240
criteria: [scenario_timeout]
