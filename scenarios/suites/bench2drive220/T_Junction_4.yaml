# T_Junction route 4 of 5: right turn from the stem of the T-junction (300, 0) of town02_stop_signs.
name: T_Junction_4
extends: T_Junction
town: town02_stop_signs
keypoints: [[298.25, 45], [265, 1.75]]
weather: 8
trigger: {from: route, s: 22}
