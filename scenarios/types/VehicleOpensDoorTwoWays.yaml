# Bench2Drive VehicleOpensDoorTwoWays (catalogue A9): a parked car opens its door into the ego lane.
name: VehicleOpensDoorTwoWays
type: VehicleOpensDoorTwoWays
description: A car parked in the kerb-side lane opens its driver door; pass it in the opposite lane.
abilities: [overtaking]
parameters:
  distance: {default: 50, unit: m}  # B2D 37-59
  direction: {default: right, unit: word}
  frequency_min: {default: 20, unit: m}   # B2D 30-40
  frequency_max: {default: 100, unit: m}  # B2D 89-98
  # OppositeActorFlow (catalogue 1.3): the cars drive at the ego's speed limit v, from L = 1.5 v
  # [km/h] + 30 m beyond the reference. Defaults: the town05_parking road of the bench2drive220
  # routes (30 km/h).
  flow_speed: {default: 8.33, unit: m/s}
  flow_half_length: {default: 75, unit: m}
points:
  alongside: {from: trigger, s: $distance}
actors:
  - {name: parked, kind: vehicle, spawn: {from: trigger, s: $distance, lane: $direction, lateral: -($lane_width - 0.95) / 4, side: $direction}}
behaviour:
  parallel:
    - criterion: {wrong_direction: off}  # for the whole scenario, as Bench2Drive's SwitchWrongDirectionTest
    - background: {leave_space_in_front: $distance + 20}
    - sequence:
        - wait:
            any:
              - ego_time_to_arrival: {point: alongside, seconds: 3.0}
              - ego_near: {point: alongside, distance: 10}
        - open_door: {actor: parked, side: left}
        - background: {stop_back_vehicles: true}
        - wait: {time: 5}
        - background: {change_opposite_behavior: {active: false}}
        - actor_flow:
            source: {point: alongside, s: $flow_half_length, lane: opposite}
            sink: {point: alongside, s: -$flow_half_length, lane: opposite}
            speed: $flow_speed
            gap: [$frequency_min, $frequency_max]
            brakes: true
end: {ego_passed: {point: alongside, s: 50}}
timeout: 240
criteria: [scenario_timeout]
