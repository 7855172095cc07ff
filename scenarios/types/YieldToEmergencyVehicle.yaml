# Bench2Drive YieldToEmergencyVehicle (catalogue B5): an emergency vehicle comes from behind.
name: YieldToEmergencyVehicle
type: YieldToEmergencyVehicle
description: An ambulance appears `distance` m behind in the ego lane at ego speed + 25 m/s; let it pass.
abilities: [give_way]
parameters:
  distance: {default: 140, unit: m}  # B2D 26-30
actors:
  - name: emergency
    kind: emergency
    model: ambulance
    appear: trigger
    lights: on
    spawn: {from: trigger, s: -$distance}
behaviour:
  parallel:
    - background: {remove_road_lane: route}
    - chase_ego: {actor: emergency, speed_over_ego: 25, detection: 10}
end:
  any:
    - {actor_near_ego: {actor: emergency, distance: 50}, delay: 10}
    - all:
        - actor_ahead_of_ego: emergency
        - {ego_drove: 50, delay: 0}
criteria:
  - yield_to_emergency_vehicle: {actor: emergency}
