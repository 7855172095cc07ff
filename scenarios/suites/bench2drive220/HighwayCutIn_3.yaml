# HighwayCutIn route 3 of 5: a car from the on-ramp merges in front of the ego.
name: HighwayCutIn_3
extends: HighwayCutIn
town: town07_highway
keypoints: [[504, -5.62], [644, -5.62]]
weather: 9
trigger: {from: route, s: 4}
parameters:
  other_actor_location_x: 527.54
  other_actor_location_y: -24.02
  merge_s: 86
