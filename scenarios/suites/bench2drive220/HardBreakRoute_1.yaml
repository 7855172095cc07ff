# HardBreakRoute route 1 of 5: background traffic brakes hard on town01_grid.
name: HardBreakRoute_1
extends: HardBreakRoute
town: town01_grid
keypoints: [[20, 194.75], [120, 194.75]]
weather: 2
trigger: {from: route, s: 13}
