# T_Junction route 3 of 5: left turn from the stem of the T-junction (150, 0) of town02_stop_signs.
name: T_Junction_3
extends: T_Junction
town: town02_stop_signs
keypoints: [[148.25, 45], [185, -1.75]]
weather: 3
trigger: {from: route, s: 22}
