# PedestrianCrossing route 4 of 5: right turn at the signalised junction (0, 400) of town08_dos_wide, approaching W.
name: PedestrianCrossing_4
extends: PedestrianCrossing
town: town08_dos_wide
keypoints: [[60, 410], [10, 445]]
weather: 5
trigger: {from: route, s: 6}
