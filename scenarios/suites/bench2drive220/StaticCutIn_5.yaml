# StaticCutIn route 5 of 5: a car of a queue in the right lane cuts into the left lane on town04_arterial.
name: StaticCutIn_5
extends: StaticCutIn
town: town04_arterial
keypoints: [[220, -1.75], [358, -1.75]]
weather: 23
trigger: {from: route, s: 12}
parameters:
  distance: 44
  direction: right
