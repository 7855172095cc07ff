# VanillaSignalizedTurnEncounterGreenLight route 1 of 5: left turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: VanillaSignalizedTurnEncounterGreenLight_1
extends: VanillaSignalizedTurnEncounterGreenLight
town: town08_dos_wide
keypoints: [[60, 402], [-2, 355]]
weather: 14
trigger: {from: route, s: 4}
