# VanillaNonSignalizedTurn route 5 of 5: right turn from the stem of the T-junction (300, 0) of town02_stop_signs.
name: VanillaNonSignalizedTurn_5
extends: VanillaNonSignalizedTurn
town: town02_stop_signs
keypoints: [[298.25, 45], [265, 1.75]]
weather: 23
trigger: {from: route, s: 4}
