# InvadingTurn route 5 of 5: oncoming cars cross the centre line on town06_rural.
name: InvadingTurn_5
extends: InvadingTurn
town: town06_rural
keypoints: [[300, -1.5], [420, -1.5]]
weather: 10
trigger: {from: route, s: 12}
parameters:
  distance: 56
  offset: 0.3
