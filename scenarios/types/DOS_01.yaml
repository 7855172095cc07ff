# DOS_01 Parked Cars (opendilab/DOS CuttingInStationaryObject, catalogue 3.3): a pedestrian seen
# on the sidewalk is hidden by two parked trucks as the ego approaches, then runs out of the gap.
name: DOS_01
type: DOS_01
description: Two trucks parked in the lane right of the ego; a walker in their gap runs across at 3 m/s.
abilities: [emergency_brake]
parameters:
  truck1_s: {default: 15.75, unit: m}  # DOS: 15.75 from T
  truck2_s: {default: 23.0, unit: m}   # DOS: 23.0 (a ~2 m gap centred at 19.4)
  walker_s: {default: 19.25, unit: m}  # DOS: 19.25, in the gap
  # m right of the sidewalk centre. DOS stands the walker at the centre; where the first
  # truck's near corner would hide that spot from the ego at T, dos100 moves it back across
  # the sidewalk so that it is seen at T, as DOS intends (docs/dos.md).
  walker_lateral: {default: 0.0, unit: m}
  # D = ego-lane centre to the walker on the sidewalk centre; the generator measures it per town.
  crossing_distance: {default: 7.25, unit: m}
  lane_hops: {default: 1, unit: lanes}  # lane hops from the truck lane to the sidewalk
  walker_speed: {default: 3.0, unit: m/s}
points:
  collision: {from: trigger, s: $walker_s}
actors:
  - {name: truck1, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck1_s, lane: right}}
  - {name: truck2, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck2_s, lane: right}}
  - {name: walker, kind: pedestrian, appear: trigger, spawn: {from: trigger, s: $walker_s, lane: sidewalk, lateral: $walker_lateral, heading: 90}}
behaviour:
  parallel:
    # DOS forces the next light on the ego's lane green for the scenario timeout (60 s).
    - traffic_lights: {ego: green, others: normal}
    - sequence:
        - background: {leave_space_in_front: $truck2_s + 10}
        - wait:
            any:
              # t_cross + reaction = D / 3.0 + 0.8 - 0.12 n_lanes
              - ego_time_to_arrival: {point: collision, seconds: $crossing_distance / $walker_speed + 0.8 - 0.12 * $lane_hops}
              - ego_near: {point: collision, distance: 6}
        - keep_velocity: {actor: walker, speed: $walker_speed, distance: 2 * $crossing_distance}
        - remove: [walker, truck1, truck2]
timeout: 60
