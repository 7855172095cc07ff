# HardBreakRoute route 2 of 5: background traffic brakes hard on town08_dos_wide.
name: HardBreakRoute_2
extends: HardBreakRoute
town: town08_dos_wide
keypoints: [[-380, -10], [-269, -10]]
weather: 15
trigger: {from: route, s: 13}
