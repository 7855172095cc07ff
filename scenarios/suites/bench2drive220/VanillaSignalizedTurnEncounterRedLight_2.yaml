# VanillaSignalizedTurnEncounterRedLight route 2 of 5: right turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: VanillaSignalizedTurnEncounterRedLight_2
extends: VanillaSignalizedTurnEncounterRedLight
town: town01_grid
keypoints: [[178, 194.75], [194.75, 165]]
weather: 1
trigger: {from: route, s: 4}
