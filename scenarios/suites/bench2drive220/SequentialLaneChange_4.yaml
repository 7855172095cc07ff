# SequentialLaneChange route 4 of 5: 2 lane change(s) to the left on town08_dos_wide.
name: SequentialLaneChange_4
extends: SequentialLaneChange
town: town08_dos_wide
keypoints: [[10, -380], [2, -260]]
weather: 8
trigger: {from: route, s: 0}
