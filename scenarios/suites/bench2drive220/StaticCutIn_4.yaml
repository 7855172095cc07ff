# StaticCutIn route 4 of 5: a car of a queue in the right lane cuts into the left lane on town08_dos_wide.
name: StaticCutIn_4
extends: StaticCutIn
town: town08_dos_wide
keypoints: [[6, -380], [6, -242]]
weather: 9
trigger: {from: route, s: 12}
parameters:
  distance: 42
  direction: right
