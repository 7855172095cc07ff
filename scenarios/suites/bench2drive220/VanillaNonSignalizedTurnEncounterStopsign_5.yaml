# VanillaNonSignalizedTurnEncounterStopsign route 5 of 5: left turn at the unsignalised junction (150, 150) of town02_stop_signs, approaching N.
name: VanillaNonSignalizedTurnEncounterStopsign_5
extends: VanillaNonSignalizedTurnEncounterStopsign
town: town02_stop_signs
keypoints: [[151.75, 105], [115, 151.75]]
weather: 5
trigger: {from: route, s: 4}
