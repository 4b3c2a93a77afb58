# Dataset preset of the paper: 12,000 training maps of 3 families, 500 validation maps,
# 500 seen-family and 500 unseen-family test maps, 50 RRT paths per map.
# Regenerate: cganrrt datagen --print-config > configs/datagen.yaml
size: 256
seed: 1
splits:
  train:
    maps: 12000
    families: [rectangles, walls, maze]
  val:
    maps: 500
    families: [rectangles, walls, maze]
  test_seen:
    maps: 500
    families: [rectangles, walls, maze]
  test_unseen:
    maps: 500
    families: [bugtraps, blobs]
problem:
  min_distance: 100
  clearance: 5
  max_attempts: 200
vehicle:
  motions: [holonomic]
  turning_radius_min: 8
  turning_radius_max: 32
  robot_radius: 2
ground_truth:
  rrt_runs: 50
  step_size: 6
  goal_radius: 3
  max_iterations: 50000
  goal_bias: 0
  stroke: 2
render:
  disc_radius: 5
  heading_length: 8
  png_compression: 1
families:
  rectangles:
    count_min: 12
    count_max: 24
    side_min: 8
    side_max: 56
  walls:
    walls_min: 1
    walls_max: 3
    thickness: 6
    gaps_min: 1
    gaps_max: 2
    gap_min: 8
    gap_max: 18
  maze:
    cells: 8
    wall: 4
    extra_openings: 0.1
  bugtraps:
    count_min: 2
    count_max: 4
    side_min: 40
    side_max: 90
    thickness: 5
  blobs:
    count_min: 10
    count_max: 22
    radius_min: 6
    radius_max: 22
    roughness: 0.35
  rooms:
    room_min: 32
    room_max: 96
    wall: 4
    door_min: 10
    door_max: 16
  caves:
    cell: 4
    fill: 0.47
    steps: 5
