# VanillaSignalizedTurnEncounterGreenLight route 5 of 5: right turn at the signalised junction (400, 0) of town08_dos_wide, approaching N.
name: VanillaSignalizedTurnEncounterGreenLight_5
extends: VanillaSignalizedTurnEncounterGreenLight
town: town08_dos_wide
keypoints: [[410, -60], [445, -10]]
weather: 7
trigger: {from: route, s: 4}
