# SequentialLaneChange route 3 of 5: 2 lane change(s) to the left on town08_dos_wide.
name: SequentialLaneChange_3
extends: SequentialLaneChange
town: town08_dos_wide
keypoints: [[-380, -10], [-260, -2]]
weather: 0
trigger: {from: route, s: 0}
