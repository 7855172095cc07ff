# Bench2Drive BlockedIntersection (catalogue D3): a stopped car blocks the junction exit.
name: BlockedIntersection
type: BlockedIntersection
description: A car stands 5 m past the junction exit; wait behind it until it leaves 10 s later.
abilities: [emergency_brake, traffic_signs]
actors:
  - name: blocker
    kind: vehicle
    appear: trigger
    spawn: {from: junction_exit, s: 5}
behaviour:
  sequence:
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true, stop_entries: true}}
    - wait: {actor_near_ego: {actor: blocker, distance: 13}}
    - wait: {time: 10}
    - remove: blocker
timeout: 240
criteria: [scenario_timeout]
