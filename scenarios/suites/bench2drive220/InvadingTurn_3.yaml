# InvadingTurn route 3 of 5: oncoming cars cross the centre line on town06_rural.
name: InvadingTurn_3
extends: InvadingTurn
town: town06_rural
keypoints: [[160, -1.5], [280, -1.5]]
weather: 9
trigger: {from: route, s: 12}
parameters:
  distance: 58
  offset: 0.31
