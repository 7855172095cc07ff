# BlockedIntersection route 3 of 5: right turn at the signalised junction (0, 0) of town08_dos_wide, approaching W.
name: BlockedIntersection_3
extends: BlockedIntersection
town: town08_dos_wide
keypoints: [[60, 10], [10, 45]]
weather: 19
trigger: {from: route, s: 6}
