# A 64 px car dataset for the car evaluation tests.
size: 64
seed: 4
splits:
  train: {maps: 2, families: [rectangles, walls, maze]}
  val: {maps: 2, families: [rectangles, walls, maze]}
  test_seen: {maps: 3, families: [rectangles, walls, maze]}
  test_unseen: {maps: 2, families: [bugtraps, blobs]}
problem: {min_distance: 30, clearance: 3}
vehicle: {motions: [dubins, reeds-shepp], turning_radius_min: 3, turning_radius_max: 6, robot_radius: 1}
ground_truth: {rrt_runs: 4, max_iterations: 5000, goal_bias: 0.05, stroke: 1}
render: {disc_radius: 2.5, heading_length: 3}
families:
  rectangles: {count_min: 3, count_max: 6, side_min: 4, side_max: 14}
  walls: {walls_min: 1, walls_max: 2, thickness: 3, gap_min: 6, gap_max: 10}
  maze: {cells: 4, wall: 2}
  bugtraps: {count_min: 1, count_max: 2, side_min: 16, side_max: 28, thickness: 2}
  blobs: {count_min: 3, count_max: 6, radius_min: 3, radius_max: 7}
