# Bench2Drive VanillaNonSignalizedTurn (catalogue H3): a plain turn at an unsignalised junction.
name: VanillaNonSignalizedTurn
type: VanillaNonSignalizedTurn
description: "No manipulation: turn at a non-signalised junction with background cross traffic."
abilities: [traffic_signs]
behaviour:
  wait: {ego_left_junction: 1}
end: {ego_passed: {from: junction_exit, s: 10}}
