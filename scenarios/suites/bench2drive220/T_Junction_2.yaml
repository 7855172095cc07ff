# T_Junction route 2 of 5: right turn from the stem of the T-junction (400, 200) of town01_grid.
name: T_Junction_2
extends: T_Junction
town: town01_grid
keypoints: [[355, 194.75], [394.75, 165]]
weather: 26
trigger: {from: route, s: 22}
