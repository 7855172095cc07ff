# Bench2Drive VehicleTurningRoutePedestrian (catalogue C5): a walker crosses the road the ego turns into.
name: VehicleTurningRoutePedestrian
type: VehicleTurningRoutePedestrian
description: A pedestrian on the outer side of the turn crosses the exit road kerb to kerb at 1.8 m/s.
abilities: [emergency_brake, traffic_signs]
parameters:
  side: {default: right, unit: word}  # left turn: right sidewalk; right turn: left
points:
  collision: {from: junction_exit, s: 0.5}
actors:
  - {name: walker, kind: pedestrian, appear: trigger, spawn: {from: junction_exit, s: 0.5, lane: sidewalk, side: $side, heading: 90}}
behaviour:
  sequence:
    - wait:
        any:
          - ego_time_to_arrival: {point: collision, seconds: 2.2}
          - ego_near: {point: collision, distance: 6}
    - keep_velocity: {actor: walker, speed: 1.8, distance: 16}
    - remove: walker
    - wait: {ego_drove: 40}
criteria: [collision]
