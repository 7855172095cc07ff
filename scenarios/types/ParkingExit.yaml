# Bench2Drive ParkingExit (catalogue G1): the ego starts parked between two cars and pulls out.
name: ParkingExit
type: ParkingExit
description: The ego starts in the lane beside the route, between two parked cars, with a car passing it.
abilities: [merging]
parameters:
  direction: {default: right, unit: word}          # side of the parking lane; B2D right
  front_vehicle_distance: {default: 20, unit: m}   # B2D 9
  behind_vehicle_distance: {default: 10, unit: m}  # B2D 9
  flow_distance: {default: 25, unit: m}            # BA spacing on the ego road
ego:
  start: {from: route, lane: $direction, lateral: ($lane_width - 1.06) / 4, side: $direction}
actors:
  - name: parked_front
    kind: vehicle
    model: parked_car
    spawn: {from: route, s: $front_vehicle_distance, lane: $direction, lateral: ($lane_width - 0.95) / 4, side: $direction}
  - name: parked_behind
    kind: vehicle
    model: parked_car
    spawn: {from: route, s: -$behind_vehicle_distance, lane: $direction, lateral: ($lane_width - 0.95) / 4, side: $direction}
  - name: passing
    kind: vehicle
    model: car
    spawn: {from: route, s: 0}
background:
  - change_road_behavior: {spawn_distance: $flow_distance}
behaviour:
  parallel:
    - sequence:
        # On autopilot from standstill beside the ego (2.5 m/s^2): pulling straight out hits it.
        - drive: {actor: passing, speed: 8, distance: 50, accel: 2.5}
        - remove: passing
    - wait: {ego_drove: $front_vehicle_distance + 15}
timeout: 240
criteria: [scenario_timeout]
