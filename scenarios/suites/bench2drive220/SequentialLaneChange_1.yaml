# SequentialLaneChange route 1 of 5: 1 lane change(s) to the left on town01_grid.
name: SequentialLaneChange_1
extends: SequentialLaneChange
town: town01_grid
keypoints: [[205.25, 20], [201.75, 140]]
weather: 10
trigger: {from: route, s: 0}
