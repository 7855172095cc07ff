# DOS_04 Red Light Infraction (opendilab/DOS OccludedCrossingJunction, catalogue 3.6): the ego goes
# straight on a forced green; a column of trucks in the lane to its left hides a car that runs its
# red light from the left, timed to meet the ego. The trucks stopping is the only cue.
name: DOS_04
type: DOS_04
description: Trucks beside the ego stop before the junction; a hidden car crosses from the left.
abilities: [emergency_brake, traffic_signs]
parameters:
  truck_s: {default: 12, unit: m}        # first truck from T
  truck_spacing: {default: 7.5, unit: m} # centre to centre
  # The column drives at 5 m/s and all trucks brake when the front one is 7 m from the
  # runner's line: the generator gives that distance (front truck to its stop point).
  truck_drive: {default: 20, unit: m}
  truck_speed: {default: 5.0, unit: m/s}
  # Runner start (catalogue: lon +38..+64.5, lat -18..-25.5, on the crossing road to the left)
  # and C, where the ego's lane line crosses the runner's line; net frame.
  runner_x: {default: 0, unit: m}
  runner_y: {default: 0, unit: m}
  conflict_x: {default: 0, unit: m}
  conflict_y: {default: 0, unit: m}
  runner_coast_speed: {default: 8.0, unit: m/s}
  runner_sync_end: {default: 1.0, unit: m}  # DOS: 6 (see the behaviour)
points:
  conflict: {at: [$conflict_x, $conflict_y]}
actors:
  - {name: truck1, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck_s, lane: left}}
  - {name: truck2, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck_s + $truck_spacing, lane: left}}
  - {name: truck3, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck_s + 2 * $truck_spacing, lane: left}}
  - {name: truck4, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {from: trigger, s: $truck_s + 3 * $truck_spacing, lane: left}}
  - {name: runner, kind: vehicle, model: car, size: [4.2, 1.9], appear: trigger, spawn: {at: [$runner_x, $runner_y]}}
behaviour:
  parallel:
    # DOS forces the ego's light green; CARLA's light group keeps the other approaches red
    # meanwhile (the runner runs that red). With `normal`, crossing background traffic entered
    # on its own green and stood in the ego's path.
    - traffic_lights: {ego: green, others: red}
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true}}
    - sequence: [{drive: {actor: truck1, speed: $truck_speed, distance: $truck_drive, ignore_lights: true}}, {stop: truck1}]
    - sequence: [{drive: {actor: truck2, speed: $truck_speed, distance: $truck_drive, ignore_lights: true}}, {stop: truck2}]
    - sequence: [{drive: {actor: truck3, speed: $truck_speed, distance: $truck_drive, ignore_lights: true}}, {stop: truck3}]
    - sequence: [{drive: {actor: truck4, speed: $truck_speed, distance: $truck_drive, ignore_lights: true}}, {stop: truck4}]
    - sequence:
        - race:
            # DOS ends the synchronisation 6 m short of C and then coasts (throttle 0) at about
            # the synchronised speed, reaching C with the ego; keep_velocity holds a fixed
            # speed instead, so the runner stays synchronised until 1 m short of C.
            - sync_arrival: {actor: runner, actor_target: conflict, ego_target: conflict, end_distance: $runner_sync_end}
            - wait: {time: 15}
        # DOS coasts on (throttle 0 above 2 m/s); here a constant coasting speed.
        - keep_velocity: {actor: runner, speed: $runner_coast_speed, distance: 40}
        - wait: {ego_drove: 30}
        - remove: [runner, truck1, truck2, truck3, truck4]
timeout: 120
