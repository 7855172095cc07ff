# Bench2Drive HazardAtSideLaneTwoWays (catalogue A8): HazardAtSideLane passed in the opposite lane.
name: HazardAtSideLaneTwoWays
type: HazardAtSideLaneTwoWays
description: Two cyclists ride at the right edge of the ego lane; overtake them in the opposite lane.
abilities: [overtaking]
parameters:
  distance: {default: 100, unit: m}             # B2D 41-45
  frequency: {default: 100, unit: m}            # BA opposite spawn distance; B2D 75-100
  bicycle_speed: {default: 10, unit: km/h}      # B2D 7-11
  bicycle_drive_distance: {default: 50, unit: m}  # B2D 80-116
actors:
  - name: bicycle1
    kind: bicycle
    spawn: {from: trigger, s: $distance, stop_at_junction: true, lateral: 0.275 * $lane_width}
  - name: bicycle2
    kind: bicycle
    spawn: {from: trigger, s: $distance + 9, stop_at_junction: true, lateral: 0.275 * $lane_width}
behaviour:
  parallel:
    - criterion: {wrong_direction: off}  # for the whole scenario, as Bench2Drive's SwitchWrongDirectionTest
    - background: {leave_space_in_front: $distance + 29}
    - background: {change_road_behavior: {extra_space: 30}}
    - drive: {actor: bicycle1, speed: $bicycle_speed / 3.6, distance: $bicycle_drive_distance}
    - drive: {actor: bicycle2, speed: $bicycle_speed / 3.6, distance: $bicycle_drive_distance}
    - sequence:
        - wait: {ego_near: {point: bicycle1, distance: 50}, delay: 5}
        - background: {change_opposite_behavior: {spawn_distance: $frequency, source_distance: 2 * $frequency}}
    - sequence:
        - wait: {ego_passed: {actor: bicycle2, s: $bicycle_drive_distance}}
        - wait: {ego_drove: 50}
timeout: 240
criteria: [scenario_timeout]
