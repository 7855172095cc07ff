# VanillaNonSignalizedTurn route 2 of 5: right turn from the stem of the T-junction (0, 200) of town01_grid.
name: VanillaNonSignalizedTurn_2
extends: VanillaNonSignalizedTurn
town: town01_grid
keypoints: [[45, 205.25], [5.25, 235]]
weather: 9
trigger: {from: route, s: 4}
