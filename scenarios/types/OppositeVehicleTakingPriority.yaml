# Bench2Drive OppositeVehicleTakingPriority (catalogue D2): a vehicle takes priority at an unsignalised junction.
name: OppositeVehicleTakingPriority
type: OppositeVehicleTakingPriority
description: A police car crosses the ego's path at 60 km/h from `direction`, ignoring priority.
abilities: [emergency_brake, traffic_signs]
parameters:
  direction: {default: right, unit: word}  # right, left or opposite approach
  approach: {default: 30, unit: m}  # spawn up to 30 m up the approach
  crossing: {default: 22, unit: m}
points:
  entry: {from: junction_entry}
  conflict: {point: entry, s: $crossing / 2}
  spawn: {point: conflict, s: 0}
actors:
  - name: adversary
    kind: emergency
    model: police
    lights: on
    appear: trigger
    spawn: {point: conflict, lateral: $crossing / 2 + $approach, side: $direction, heading: 90}
behaviour:
  parallel:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, remove_entries: true, remove_exits: true, stop_entries: true}}
    - sequence:
        - wait:
            any:
              - ego_time_to_arrival: {point: conflict, seconds: 2.2}
              - ego_near: {point: conflict, distance: 12}
        - keep_velocity: {actor: adversary, speed: 16.7, distance: 2 * ($crossing / 2 + $approach) + 10}
        - remove: adversary
end: {ego_left_junction: 1}
