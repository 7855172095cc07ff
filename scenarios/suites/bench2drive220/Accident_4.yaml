# Accident route 4 of 5: crash scene in the right lane of town08_dos_wide.
name: Accident_4
extends: Accident
town: town08_dos_wide
keypoints: [[10, -380], [10, -253]]
weather: 18
trigger: {from: route, s: 12}
parameters:
  distance: 41
  direction: right
  speed: 55
