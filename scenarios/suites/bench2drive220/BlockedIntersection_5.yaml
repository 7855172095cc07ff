# BlockedIntersection route 5 of 5: right turn at the signalised junction (0, 400) of town08_dos_wide, approaching S.
name: BlockedIntersection_5
extends: BlockedIntersection
town: town08_dos_wide
keypoints: [[-10, 460], [-45, 410]]
weather: 1
trigger: {from: route, s: 6}
