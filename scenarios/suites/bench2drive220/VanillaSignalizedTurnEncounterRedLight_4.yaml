# VanillaSignalizedTurnEncounterRedLight route 4 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching N.
name: VanillaSignalizedTurnEncounterRedLight_4
extends: VanillaSignalizedTurnEncounterRedLight
town: town08_dos_wide
keypoints: [[402, -38], [355, 2]]
weather: 10
trigger: {from: route, s: 4}
