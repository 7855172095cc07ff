# SequentialLaneChange route 2 of 5: 1 lane change(s) to the left on town01_grid.
name: SequentialLaneChange_2
extends: SequentialLaneChange
town: town01_grid
keypoints: [[20, 194.75], [140, 198.25]]
weather: 19
trigger: {from: route, s: 0}
