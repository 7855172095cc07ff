# Bench2Drive HighwayCutIn (catalogue B3): a car from the on-ramp cuts into the ego lane.
name: HighwayCutIn
type: HighwayCutIn
description: The ramp car's speed is synchronised to meet the ego at the merge, then it cuts left at 80 % of the ego's speed.
abilities: [merging]
parameters:
  other_actor_location_x: {default: 0, unit: m}  # <other_actor_location>, net frame
  other_actor_location_y: {default: 0, unit: m}
  merge_s: {default: 60, unit: m}  # where the ramp joins, along the route from T
actors:
  - {name: merger, kind: vehicle, appear: trigger, spawn: {at: [$other_actor_location_x, $other_actor_location_y]}}
behaviour:
  sequence:
    - background: {handle_junction: {clear_junction: true, remove_entries: true, extend_road_exit: 170}}
    - sync_arrival: {actor: merger, actor_target: {from: trigger, s: $merge_s, lane: right}, ego_target: {from: trigger, s: $merge_s}, end_distance: 5}
    - cut_in: {actor: merger, direction: left, speed_ego_percent: 80, same_lane_time: 0.3, change_time: 2, other_lane_time: 3}
    - remove: merger
