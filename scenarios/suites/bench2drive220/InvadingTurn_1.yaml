# InvadingTurn route 1 of 5: oncoming cars cross the centre line on town06_rural.
name: InvadingTurn_1
extends: InvadingTurn
town: town06_rural
keypoints: [[20, -1.5], [140, -1.5]]
weather: 8
trigger: {from: route, s: 12}
parameters:
  distance: 55
  offset: 0.26
