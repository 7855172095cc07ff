# ControlLoss route 4 of 5: debris perturbs the ego on town01_grid.
name: ControlLoss_4
extends: ControlLoss
town: town01_grid
keypoints: [[205.25, 20], [205.25, 145]]
weather: 26
trigger: {from: route, s: 12}
