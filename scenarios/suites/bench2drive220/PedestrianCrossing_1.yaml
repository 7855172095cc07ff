# PedestrianCrossing route 1 of 5: straight turn at the signalised junction (200, 200) of town01_grid, approaching N.
name: PedestrianCrossing_1
extends: PedestrianCrossing
town: town01_grid
keypoints: [[205.25, 155], [205.25, 235]]
weather: 18
trigger: {from: route, s: 6}
