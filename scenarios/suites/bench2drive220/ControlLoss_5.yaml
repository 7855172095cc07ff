# ControlLoss route 5 of 5: debris perturbs the ego on town01_grid.
name: ControlLoss_5
extends: ControlLoss
town: town01_grid
keypoints: [[20, 194.75], [154, 194.75]]
weather: 12
trigger: {from: route, s: 12}
