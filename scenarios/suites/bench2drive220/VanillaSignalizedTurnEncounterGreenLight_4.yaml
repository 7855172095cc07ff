# VanillaSignalizedTurnEncounterGreenLight route 4 of 5: right turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: VanillaSignalizedTurnEncounterGreenLight_4
extends: VanillaSignalizedTurnEncounterGreenLight
town: town08_dos_wide
keypoints: [[60, 10], [10, 45]]
weather: 2
trigger: {from: route, s: 4}
