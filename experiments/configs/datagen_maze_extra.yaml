# Extra maze maps for the maze-weighted run (experiments/configs/full_maze.yaml): the
# paper preset's maze family alone, 8,000 training maps from another seed (no map repeats the
# paper dataset's), no validation or test maps (those stay the paper dataset's).
#   cganrrt datagen --config experiments/configs/datagen_maze_extra.yaml --out data/maze_extra
size: 256
seed: 16
splits:
  train:
    maps: 8000
    families: [maze]
  val:
    maps: 0
    families: [maze]
  test_seen:
    maps: 0
    families: [maze]
  test_unseen:
    maps: 0
    families: [bugtraps]
problem:
  min_distance: 100
  clearance: 5
  max_attempts: 200
ground_truth:
  rrt_runs: 50
  step_size: 6
  goal_radius: 3
  max_iterations: 50000
  stroke: 2
render:
  disc_radius: 5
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
