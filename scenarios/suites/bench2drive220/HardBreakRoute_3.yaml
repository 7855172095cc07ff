# HardBreakRoute route 3 of 5: background traffic brakes hard on town08_dos_wide.
name: HardBreakRoute_3
extends: HardBreakRoute
town: town08_dos_wide
keypoints: [[10, -380], [10, -258]]
weather: 3
trigger: {from: route, s: 13}
