# VanillaSignalizedTurnEncounterRedLight route 5 of 5: right turn at the signalised junction (0, 400) of town08_dos_wide, approaching S.
name: VanillaSignalizedTurnEncounterRedLight_5
extends: VanillaSignalizedTurnEncounterRedLight
town: town08_dos_wide
keypoints: [[-10, 438], [-45, 410]]
weather: 14
trigger: {from: route, s: 4}
