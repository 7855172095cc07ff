# VanillaSignalizedTurnEncounterRedLight route 1 of 5: left turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: VanillaSignalizedTurnEncounterRedLight_1
extends: VanillaSignalizedTurnEncounterRedLight
town: town08_dos_wide
keypoints: [[402, 362], [355, 402]]
weather: 23
trigger: {from: route, s: 4}
