# VanillaSignalizedTurnEncounterGreenLight route 3 of 5: left turn at the signalised junction (200, 200) of town01_grid, approaching E.
name: VanillaSignalizedTurnEncounterGreenLight_3
extends: VanillaSignalizedTurnEncounterGreenLight
town: town01_grid
keypoints: [[155, 198.25], [201.75, 235]]
weather: 25
trigger: {from: route, s: 4}
