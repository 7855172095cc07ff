# StaticCutIn route 3 of 5: a car of a queue in the right lane cuts into the left lane on town08_dos_wide.
name: StaticCutIn_3
extends: StaticCutIn
town: town08_dos_wide
keypoints: [[-380, -6], [-242, -6]]
weather: 22
trigger: {from: route, s: 12}
parameters:
  distance: 40
  direction: right
