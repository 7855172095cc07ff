# Bench2Drive ParkingCrossingPedestrian (catalogue C2): a walker steps out in front of a parked car.
name: ParkingCrossingPedestrian
type: ParkingCrossingPedestrian
description: A pedestrian hidden in front of a parked car crosses 8 m at 2 m/s.
abilities: [emergency_brake]
parameters:
  distance: {default: 12, unit: m}      # B2D 36-45
  direction: {default: right, unit: word}
  crossing_angle: {default: 0, unit: deg}  # B2D 0-12
points:
  beside_walker: {from: trigger, s: $distance + 2.75}
actors:
  - name: parked
    kind: vehicle
    model: parked_car
    spawn: {from: trigger, s: $distance, lateral: $lane_width, side: $direction}
  - name: walker
    kind: pedestrian
    appear: trigger
    spawn: {from: trigger, s: $distance + 2.75, lateral: $lane_width, side: $direction, heading: 90 + $crossing_angle}
behaviour:
  sequence:
    - wait:
        any:
          - ego_time_to_arrival: {point: beside_walker, seconds: 2.15 + 0.1 * floor($crossing_angle / 5)}
          - ego_near: {point: beside_walker, distance: 6}
    - keep_velocity: {actor: walker, speed: 2.0, distance: 8}
    - remove: [walker, parked]
    - wait: {ego_drove: 40}
background:
  - leave_space_in_front: $distance + 15
