# ControlLoss route 1 of 5: debris perturbs the ego on town08_dos_wide.
name: ControlLoss_1
extends: ControlLoss
town: town08_dos_wide
keypoints: [[-380, -10], [-280, -10]]
weather: 10
trigger: {from: route, s: 12}
