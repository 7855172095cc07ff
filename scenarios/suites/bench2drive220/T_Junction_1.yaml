# T_Junction route 1 of 5: left turn from the stem of the T-junction (0, 200) of town01_grid.
name: T_Junction_1
extends: T_Junction
town: town01_grid
keypoints: [[45, 201.75], [-1.75, 165]]
weather: 21
trigger: {from: route, s: 22}
