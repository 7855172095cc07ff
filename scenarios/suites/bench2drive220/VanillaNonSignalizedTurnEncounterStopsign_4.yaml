# VanillaNonSignalizedTurnEncounterStopsign route 4 of 5: left turn from the stem of the T-junction (150, 300) of town02_stop_signs.
name: VanillaNonSignalizedTurnEncounterStopsign_4
extends: VanillaNonSignalizedTurnEncounterStopsign
town: town02_stop_signs
keypoints: [[151.75, 255], [115, 301.75]]
weather: 0
trigger: {from: route, s: 4}
