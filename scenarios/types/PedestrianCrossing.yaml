# Bench2Drive PedestrianCrossing (catalogue C3): three walkers cross at the junction entry.
name: PedestrianCrossing
type: PedestrianCrossing
description: Three pedestrians wait U(0, 1.5) s and cross the road at U(1.3, 2.0) m/s before the junction.
abilities: [emergency_brake, traffic_signs]
points:
  collision: {from: junction_entry}
actors:
  - {name: walker1, kind: pedestrian, appear: trigger, spawn: {from: junction_entry, s: 0.4, lane: sidewalk, lateral: 1.5, heading: 90}}
  - {name: walker2, kind: pedestrian, appear: trigger, spawn: {from: junction_entry, s: 1.0, lane: sidewalk, lateral: 2.5, heading: 90}}
  - {name: walker3, kind: pedestrian, appear: trigger, spawn: {from: junction_entry, s: 1.6, lane: sidewalk, lateral: 0.5, heading: 90}}
behaviour:
  sequence:
    - background: {handle_junction: {clear_ego_entry: true}}
    - wait:
        any:
          - ego_time_to_arrival: {point: collision, seconds: 3.5}
          - ego_near: {point: collision, distance: 12}
    - parallel:
        - sequence:
            - wait: {time: {from: 0, to: 1.5}}
            - keep_velocity: {actor: walker1, speed: {from: 1.3, to: 2.0}, distance: 2.3 * 8}
        - sequence:
            - wait: {time: {from: 0, to: 1.5}}
            - keep_velocity: {actor: walker2, speed: {from: 1.3, to: 2.0}, distance: 2.3 * 9}
        - sequence:
            - wait: {time: {from: 0, to: 1.5}}
            - keep_velocity: {actor: walker3, speed: {from: 1.3, to: 2.0}, distance: 2.3 * 7}
    - remove: [walker1, walker2, walker3]
    - wait: {ego_drove: 40}
