# VanillaSignalizedTurnEncounterGreenLight route 2 of 5: left turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: VanillaSignalizedTurnEncounterGreenLight_2
extends: VanillaSignalizedTurnEncounterGreenLight
town: town08_dos_wide
keypoints: [[402, 340], [355, 402]]
weather: 20
trigger: {from: route, s: 4}
