# Bench2Drive VanillaSignalizedTurnEncounterGreenLight (catalogue H1): a short green, then all red.
name: VanillaSignalizedTurnEncounterGreenLight
type: VanillaSignalizedTurnEncounterGreenLight
description: Ego green 5 s, all red 5 s, then the normal cycle; obey the light.
abilities: [traffic_signs]
behaviour:
  sequence:
    - traffic_lights: {ego: green, others: red, duration: 5}
    - traffic_lights: {ego: red, others: red, duration: 5}
    - traffic_lights: {ego: normal, others: normal}
    - wait: {ego_left_junction: 1}
end: {ego_passed: {from: junction_exit, s: 10}}
