# VanillaNonSignalizedTurn route 4 of 5: right turn from the stem of the T-junction (150, 0) of town02_stop_signs.
name: VanillaNonSignalizedTurn_4
extends: VanillaNonSignalizedTurn
town: town02_stop_signs
keypoints: [[148.25, 45], [115, 1.75]]
weather: 19
trigger: {from: route, s: 4}
