# VanillaNonSignalizedTurn route 1 of 5: right turn from the stem of the T-junction (200, 0) of town01_grid.
name: VanillaNonSignalizedTurn_1
extends: VanillaNonSignalizedTurn
town: town01_grid
keypoints: [[194.75, 45], [165, 5.25]]
weather: 5
trigger: {from: route, s: 4}
