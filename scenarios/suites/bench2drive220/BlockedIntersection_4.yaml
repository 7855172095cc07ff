# BlockedIntersection route 4 of 5: left turn at the signalised junction (400, 0) of town08_dos_wide, approaching N.
name: BlockedIntersection_4
extends: BlockedIntersection
town: town08_dos_wide
keypoints: [[402, -60], [355, 2]]
weather: 23
trigger: {from: route, s: 6}
