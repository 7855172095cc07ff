# T_Junction route 5 of 5: right turn from the stem of the T-junction (150, 300) of town02_stop_signs.
name: T_Junction_5
extends: T_Junction
town: town02_stop_signs
keypoints: [[151.75, 255], [185, 298.25]]
weather: 12
trigger: {from: route, s: 22}
