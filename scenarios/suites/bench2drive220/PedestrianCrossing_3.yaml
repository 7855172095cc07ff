# PedestrianCrossing route 3 of 5: right turn at the signalised junction (400, 0) of town08_dos_wide, approaching E.
name: PedestrianCrossing_3
extends: PedestrianCrossing
town: town08_dos_wide
keypoints: [[340, -10], [390, -45]]
weather: 0
trigger: {from: route, s: 6}
