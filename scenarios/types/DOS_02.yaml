# DOS_02 Sudden Brake (opendilab/DOS CuttingInActiveObject, catalogue 3.4): two trucks in the lane
# right of the ego brake for two pedestrians the ego cannot see; the braking is the only cue.
name: DOS_02
type: DOS_02
description: Trucks beside the ego drive at 5.5 m/s and stop; two walkers cross in front of them at 3.6 m/s.
abilities: [emergency_brake]
parameters:
  truck1_s: {default: 15.0, unit: m}
  truck2_s: {default: 24.0, unit: m}
  walker1_s: {default: 42.5, unit: m}
  walker2_s: {default: 43.3, unit: m}
  truck_speed: {default: 5.5, unit: m/s}
  walker_speed: {default: 3.6, unit: m/s}
  # D = dist(P, walker 1) = 1.75 w (one lane to the right lane's centre, 0.75 w to the kerb).
  crossing_distance: {default: 7.0, unit: m}
points:
  collision: {from: trigger, s: $walker1_s}
actors:
  - {name: truck1, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck1_s, lane: right}}
  - {name: truck2, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck2_s, lane: right}}
  - {name: walker1, kind: pedestrian, appear: trigger, spawn: {from: trigger, s: $walker1_s, lane: right, lateral: 0.75 * $lane_width, heading: 90}}
  - {name: walker2, kind: pedestrian, appear: trigger, spawn: {from: trigger, s: $walker2_s, lane: right, lateral: 0.75 * $lane_width, heading: 90}}
behaviour:
  parallel:
    - traffic_lights: {ego: green, others: normal}
    - background: {leave_space_in_front: $walker2_s + 10}
    - sequence:
        # DOS: each truck brakes after (42.5 - s_truck + 0.6) x 0.51 (truck 1) / 0.68 (truck 2) m.
        - drive: {actor: truck1, speed: $truck_speed, distance: ($walker1_s - $truck1_s + 0.6) * 0.51}
        - stop: truck1
    - sequence:
        - drive: {actor: truck2, speed: $truck_speed, distance: ($walker1_s - $truck2_s + 0.6) * 0.68}
        - stop: truck2
    - sequence:
        - wait: {time: 0.45}
        - wait:
            any:
              # t_cross + 0.35 - 0.45 = D / 3.6 - 0.1
              - ego_time_to_arrival: {point: collision, seconds: $crossing_distance / $walker_speed + 0.35 - 0.45}
              - ego_near: {point: collision, distance: 8}
        - parallel:
            - keep_velocity: {actor: walker1, speed: $walker_speed, distance: 2 * $crossing_distance}
            - keep_velocity: {actor: walker2, speed: $walker_speed, distance: 2 * $crossing_distance}
        - wait: {time: 2}
        - remove: [walker1, walker2, truck1, truck2]
        - wait: {ego_drove: 40}
timeout: 90
