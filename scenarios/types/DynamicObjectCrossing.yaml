# Bench2Drive DynamicObjectCrossing (catalogue C1): a walker steps out from behind a roadside object.
name: DynamicObjectCrossing
type: DynamicObjectCrossing
description: A pedestrian hidden behind a prop on the sidewalk crosses the road at 2 m/s.
abilities: [emergency_brake]
parameters:
  distance: {default: 12, unit: m}  # B2D 40-50
  direction: {default: right, unit: word}
  blocker_model: {default: advertisement, unit: word}  # static.prop.advertisement or container
  crossing_angle: {default: 0, unit: deg}  # B2D 0-11
points:
  collision: {from: trigger, s: $distance}
actors:
  - {name: blocker, kind: static, model: advertisement, spawn: {from: trigger, s: $distance, lane: sidewalk, side: $direction, heading: 90}}
  - {name: walker, kind: pedestrian, appear: trigger, spawn: {from: trigger, s: $distance + 1.5, lane: sidewalk, side: $direction, heading: 90 + $crossing_angle}}
behaviour:
  sequence:
    - background: {leave_space_in_front: $distance + 10}
    - wait:
        any:
          - ego_time_to_arrival: {point: collision, seconds: 2.1 + 0.1 * floor($crossing_angle / 5)}
          - ego_near: {point: collision, distance: 6}
    - background: {leave_crossing_space: collision}
    - keep_velocity: {actor: walker, speed: 2.0, distance: 16}
    - remove: [walker, blocker]
    - wait: {ego_drove: 40}
