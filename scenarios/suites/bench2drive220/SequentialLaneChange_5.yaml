# SequentialLaneChange route 5 of 5: 1 lane change(s) to the left on town04_arterial.
name: SequentialLaneChange_5
extends: SequentialLaneChange
town: town04_arterial
keypoints: [[220, -5.25], [340, -1.75]]
weather: 15
trigger: {from: route, s: 0}
