# Bench2Drive VehicleTurningRoute (catalogue C4): a cyclist crosses the road the ego turns into.
name: VehicleTurningRoute
type: VehicleTurningRoute
description: A cyclist on the right sidewalk 11 m past the junction exit crosses at 1.8 m/s.
abilities: [emergency_brake, traffic_signs]
points:
  collision: {from: junction_exit, s: 11}
actors:
  - {name: cyclist, kind: bicycle, spawn: {from: junction_exit, s: 11, lane: sidewalk, heading: 90}}
behaviour:
  sequence:
    - wait:
        any:
          - ego_time_to_arrival: {point: collision, seconds: 1.8}
          - ego_near: {point: collision, distance: 6}
    - background: {leave_crossing_space: collision}
    - keep_velocity: {actor: cyclist, speed: 1.8, distance: 14}
    - remove: cyclist
    - wait: {ego_drove: 40}
