# VanillaNonSignalizedTurnEncounterStopsign route 3 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching E.
name: VanillaNonSignalizedTurnEncounterStopsign_3
extends: VanillaNonSignalizedTurnEncounterStopsign
town: town02_stop_signs
keypoints: [[105, 148.25], [151.75, 185]]
weather: 22
trigger: {from: route, s: 4}
