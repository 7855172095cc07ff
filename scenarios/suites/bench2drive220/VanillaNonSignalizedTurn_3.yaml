# VanillaNonSignalizedTurn route 3 of 5: right turn from the stem of the T-junction (400, 200) of town01_grid.
name: VanillaNonSignalizedTurn_3
extends: VanillaNonSignalizedTurn
town: town01_grid
keypoints: [[355, 194.75], [394.75, 165]]
weather: 13
trigger: {from: route, s: 4}
