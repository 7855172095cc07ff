# PedestrianCrossing route 5 of 5: right turn at the signalised junction (400, 400) of town08_dos_wide, approaching N.
name: PedestrianCrossing_5
extends: PedestrianCrossing
town: town08_dos_wide
keypoints: [[410, 340], [445, 390]]
weather: 9
trigger: {from: route, s: 6}
