# ControlLoss route 3 of 5: debris perturbs the ego on town04_arterial.
name: ControlLoss_3
extends: ControlLoss
town: town04_arterial
keypoints: [[220, -5.25], [337, -5.25]]
weather: 11
trigger: {from: route, s: 12}
