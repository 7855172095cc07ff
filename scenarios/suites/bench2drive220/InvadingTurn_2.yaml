# InvadingTurn route 2 of 5: oncoming cars cross the centre line on town06_rural.
name: InvadingTurn_2
extends: InvadingTurn
town: town06_rural
keypoints: [[480, 1.5], [360, 1.5]]
weather: 22
trigger: {from: route, s: 12}
parameters:
  distance: 55
  offset: 0.32
