# InvadingTurn route 4 of 5: oncoming cars cross the centre line on town06_rural.
name: InvadingTurn_4
extends: InvadingTurn
town: town06_rural
keypoints: [[340, 1.5], [220, 1.5]]
weather: 23
trigger: {from: route, s: 12}
parameters:
  distance: 55
  offset: 0.19
