# Bench2Drive StaticCutIn (catalogue B2): one car of a stationary queue cuts into the ego lane.
name: StaticCutIn
type: StaticCutIn
description: A queue of six cars stands in the side lane; the third cuts in at the ego's speed.
abilities: [emergency_brake]
parameters:
  distance: {default: 100, unit: m}     # B2D 40-45
  direction: {default: right, unit: word}
points:
  beside_adversary: {from: trigger, s: $distance + 22}
actors:
  - {name: queue1, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance, lane: $direction}}
  - {name: queue2, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance + 11, lane: $direction}}
  - {name: adversary, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance + 22, lane: $direction}}
  - {name: queue4, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance + 33, lane: $direction}}
  - {name: queue5, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance + 44, lane: $direction}}
  - {name: queue6, kind: vehicle, appear: trigger, spawn: {from: trigger, s: $distance + 55, lane: $direction}}
behaviour:
  race:
    - sequence:
        - background: {leave_space_in_front: $distance + 66}
        - wait:
            any:
              - ego_time_to_arrival: {point: beside_adversary, seconds: 2.7}
              - ego_near: {point: beside_adversary, distance: 15}
        - background: {change_road_behavior: {extra_space: 30}}
        - background: {remove_road_lane: $direction}
        # From standstill: CARLA's lane change path clamps to 0.1 m (here the 3 m minimum), and
        # the car gathers speed under physics (2.5 m/s^2) while the ego closes in.
        - cut_in: {actor: adversary, direction: left, speed_ego_percent: 100, same_lane_time: 0, change_time: 0, other_lane_time: 2, then_speed: 16.7, then_distance: 70, accel: 2.5}
    - sequence:
        - wait: {ego_near: {point: beside_adversary, distance: 15}}
        - wait: {time: 30}
