# A 64 px dataset for the training tests.
size: 64
seed: 3
splits:
  train: {maps: 12, families: [rectangles, walls, maze]}
  val: {maps: 4, families: [rectangles, walls, maze]}
  test_seen: {maps: 2, families: [rectangles, walls, maze]}
  test_unseen: {maps: 2, families: [bugtraps, blobs]}
problem: {min_distance: 30, clearance: 2}
ground_truth: {rrt_runs: 10, stroke: 1}
render: {disc_radius: 2.5}
families:
  rectangles: {count_min: 3, count_max: 6, side_min: 4, side_max: 14}
  walls: {walls_min: 1, walls_max: 2, thickness: 3, gap_min: 5, gap_max: 9}
  maze: {cells: 4, wall: 2}
  bugtraps: {count_min: 1, count_max: 2, side_min: 16, side_max: 28, thickness: 2}
  blobs: {count_min: 3, count_max: 6, radius_min: 3, radius_max: 7}
