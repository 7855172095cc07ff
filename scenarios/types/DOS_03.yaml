# DOS_03 Left Turn (opendilab/DOS OccludedLeftCrossingJunction, catalogue 3.5): an unprotected left
# turn on a forced green; a truck turning left from the innermost oncoming lane hides a car that
# comes straight on in the outer oncoming lane, 15 m behind it.
name: DOS_03
type: DOS_03
description: A slow truck turning across the junction hides an oncoming car synchronised with the ego.
abilities: [give_way, traffic_signs]
parameters:
  # Net-frame positions the generator computes from the catalogue's trigger-frame ranges:
  # truck start lon +40..+54.5, lat -2..-4.4 (innermost oncoming lane, past the junction);
  # truck target lon +24..+36.5, lat +17..+26.5 (the road on the ego's right).
  truck_x: {default: 0, unit: m}
  truck_y: {default: 0, unit: m}
  target_x: {default: 0, unit: m}
  target_y: {default: 0, unit: m}
  # C: the ego's path inside the junction where the car's lane crosses it.
  conflict_x: {default: 0, unit: m}
  conflict_y: {default: 0, unit: m}
  truck_speed: {default: 2.0, unit: m/s}
  car_gap: {default: 15, unit: m}  # car behind the truck
  car_speed: {default: 7.0, unit: m/s}  # KeepVelocity once within 12 m of C
  car_coast: {default: 25, unit: m}  # on at that speed after DOS's 20 m, then it leaves
points:
  conflict: {at: [$conflict_x, $conflict_y]}
  truck_target: {at: [$target_x, $target_y]}
actors:
  - {name: truck, kind: vehicle, model: truck, size: [5.2, 2.6], appear: trigger, spawn: {at: [$truck_x, $truck_y]}}
  - {name: car, kind: vehicle, model: car, size: [4.2, 1.9], appear: trigger, spawn: {actor: truck, s: -$car_gap, lane: right}}
background:
  - change_opposite_behavior: {active: false}
behaviour:
  parallel:
    # DOS forces the ego's light green for the scenario's time; CARLA's light group gives green
    # to one approach at a time, so the junction's other approaches stay red (with `normal`
    # crossing traffic entered on its own green and stood in the ego's path).
    - traffic_lights: {ego: green, others: red}
    - background: {handle_junction: {clear_junction: true, clear_ego_entry: true}}
    - drive: {actor: truck, speed: $truck_speed, target: truck_target, ignore_lights: true}
    - sequence:
        - wait: {time: 1.5}
        - sync_arrival: {actor: car, actor_target: conflict, ego_target: conflict, end_distance: 12}
        - keep_velocity: {actor: car, speed: $car_speed, distance: 20}
        # DOS's car rolls on (throttle 0) after its 20 m until the scenario ends; it coasts on
        # out of the junction here and leaves, rather than stopping dead 8 m past C, where
        # background traffic queued behind it across the ego's turn.
        - keep_velocity: {actor: car, speed: $car_speed, distance: $car_coast}
        - remove: [car]
end: {all: [{actor_done: truck}, {actor_done: car}]}
timeout: 120
