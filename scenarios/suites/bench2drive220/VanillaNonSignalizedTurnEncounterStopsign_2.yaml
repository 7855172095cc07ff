# VanillaNonSignalizedTurnEncounterStopsign route 2 of 5: left turn from the stem of the T-junction (150, 0) of town02_stop_signs.
name: VanillaNonSignalizedTurnEncounterStopsign_2
extends: VanillaNonSignalizedTurnEncounterStopsign
town: town02_stop_signs
keypoints: [[148.25, 45], [185, -1.75]]
weather: 18
trigger: {from: route, s: 4}
