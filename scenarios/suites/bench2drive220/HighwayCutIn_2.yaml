# HighwayCutIn route 2 of 5: a car from the on-ramp merges in front of the ego.
name: HighwayCutIn_2
extends: HighwayCutIn
town: town07_highway
keypoints: [[492, -5.62], [632, -5.62]]
weather: 22
trigger: {from: route, s: 4}
parameters:
  other_actor_location_x: 527.54
  other_actor_location_y: -24.02
  merge_s: 98
