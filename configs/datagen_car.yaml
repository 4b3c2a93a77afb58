# Car dataset: the paper preset's families and splits (train on three, test on seen and unseen
# families) for cars. Each map draws a motion (Dubins or Reeds-Shepp) and a turning radius in
# 8-32 px, start and goal headings uniformly; the inputs carry heading strokes
# (core::draw_problem with yaws) and the truth overlays 20 runs of the car's own RRT.
# 20 runs rather than the paper's 50, with a 0.05 goal bias and 20,000 iterations per run, make
# 4,000 training maps in about 55 minutes on 2 cores (docs/benchmarks.md, "Dataset generation").
#   cganrrt datagen --config configs/datagen_car.yaml --out data/car
size: 256
seed: 1
splits:
  train:
    maps: 4000
    families: [rectangles, walls, maze]
  val:
    maps: 200
    families: [rectangles, walls, maze]
  test_seen:
    maps: 200
    families: [rectangles, walls, maze]
  test_unseen:
    maps: 200
    families: [bugtraps, blobs]
problem:
  min_distance: 100
  clearance: 5
  max_attempts: 200
vehicle:
  motions: [dubins, reeds-shepp]
  turning_radius_min: 8
  turning_radius_max: 32
  robot_radius: 2
ground_truth:
  rrt_runs: 20
  step_size: 6
  goal_radius: 3
  max_iterations: 20000
  goal_bias: 0.05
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
