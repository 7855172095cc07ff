# HardBreakRoute route 5 of 5: background traffic brakes hard on town01_grid.
name: HardBreakRoute_5
extends: HardBreakRoute
town: town01_grid
keypoints: [[205.25, 20], [205.25, 165]]
weather: 5
trigger: {from: route, s: 13}
