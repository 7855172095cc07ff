# Bench2Drive ParkingCutIn (catalogue B1): a parked car pulls out in front of the ego.
name: ParkingCutIn
type: ParkingCutIn
description: A car parked at 35 m, hidden by another at 28 m, merges into the ego lane at 20 km/h.
abilities: [emergency_brake]
parameters:
  direction: {default: right, unit: word}
points:
  beside_adversary: {from: trigger, s: 35}
actors:
  - {name: blocker, kind: vehicle, model: parked_car, spawn: {from: trigger, s: 28, lane: $direction, lateral: ($lane_width - 0.95) / 4, side: $direction}}
  - {name: adversary, kind: vehicle, spawn: {from: trigger, s: 35, lane: $direction, lateral: ($lane_width - 0.95) / 4, side: $direction}}
behaviour:
  sequence:
    - background: {leave_space_in_front: 45}
    - wait:
        any:
          - ego_time_to_arrival: {point: beside_adversary, seconds: 2.35}
          - ego_near: {point: beside_adversary, distance: 10}
    - background: {change_road_behavior: {extra_space: 20}}
    - cut_in: {actor: adversary, direction: left, speed: 20 / 3.6, same_lane_time: 0, change_time: 3, other_lane_time: 2, then_speed: 20 / 3.6, then_distance: 27, accel: 2.5}
    - remove: [adversary, blocker]
