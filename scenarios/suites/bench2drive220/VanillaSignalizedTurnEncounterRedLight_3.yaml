# VanillaSignalizedTurnEncounterRedLight route 3 of 5: right turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: VanillaSignalizedTurnEncounterRedLight_3
extends: VanillaSignalizedTurnEncounterRedLight
town: town08_dos_wide
keypoints: [[38, 10], [10, 45]]
weather: 6
trigger: {from: route, s: 4}
