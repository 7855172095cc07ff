# PedestrianCrossing route 2 of 5: straight turn at the signalised junction (0, 0) of town08_dos_wide, approaching S.
name: PedestrianCrossing_2
extends: PedestrianCrossing
town: town08_dos_wide
keypoints: [[-10, 60], [-10, -45]]
weather: 22
trigger: {from: route, s: 6}
