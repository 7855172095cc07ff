# The default suite: five routes on the first built-in town (routes/towns/town01_grid), chosen so
# that together they cross the signalised four-way junction c (200, 200) straight, left and right,
# and the priority T-junction s (200, 0) straight and from its minor road.
# Keypoints are in the net frame (x east, y north, metres), on the right-hand side of the road.
name: town01_default
town: town01_grid
seed: 2026
background_vehicles: 30
routes:
  - id: signal_straight_east
    keypoints: [[20, 197], [380, 197]]
  - id: signal_left_to_north
    keypoints: [[30, 197], [203, 370]]
  - id: signal_right_to_east
    keypoints: [[203, 30], [370, 197]]
  - id: priority_straight_east
    keypoints: [[20, -3], [380, -3]]
  - id: priority_minor_left_to_east
    keypoints: [[197, 170], [197, 40], [370, -3]]
