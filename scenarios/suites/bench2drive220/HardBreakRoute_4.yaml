# HardBreakRoute route 4 of 5: background traffic brakes hard on town04_arterial.
name: HardBreakRoute_4
extends: HardBreakRoute
town: town04_arterial
keypoints: [[220, -5.25], [353, -5.25]]
weather: 18
trigger: {from: route, s: 13}
