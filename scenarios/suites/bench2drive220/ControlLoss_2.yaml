# ControlLoss route 2 of 5: debris perturbs the ego on town08_dos_wide.
name: ControlLoss_2
extends: ControlLoss
town: town08_dos_wide
keypoints: [[10, -380], [10, -272]]
weather: 25
trigger: {from: route, s: 12}
