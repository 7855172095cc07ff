# Bench2Drive VanillaSignalizedTurnEncounterRedLight (catalogue H2): red for 5 s, then green.
name: VanillaSignalizedTurnEncounterRedLight
type: VanillaSignalizedTurnEncounterRedLight
description: Ego red 5 s, then ego green and others red until the end; stop, then go.
abilities: [traffic_signs]
behaviour:
  sequence:
    - traffic_lights: {ego: red, others: red, duration: 5}
    - traffic_lights: {ego: green, others: red}
    - wait: {ego_left_junction: 1}
end: {ego_passed: {from: junction_exit, s: 10}}
