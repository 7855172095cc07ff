# Bench2Drive VanillaNonSignalizedTurnEncounterStopsign (catalogue H4): a turn at a stop sign.
name: VanillaNonSignalizedTurnEncounterStopsign
type: VanillaNonSignalizedTurnEncounterStopsign
description: "The junction has a stop sign: stop fully, then turn."
abilities: [traffic_signs]
behaviour:
  wait: {ego_left_junction: 1}
end: {ego_passed: {from: junction_exit, s: 10}}
