# The bundled car model's dataset (models/car/README.md): the car dataset of
# configs/datagen_car.yaml (the same families, splits, seed and cars) with another truth, the car
# lattice's heading-aware corridor at slack 0.05 (every pixel a lattice path within 5% of the
# lattice's best passes through) instead of 20 runs of the car's RRT. It holds the car's
# near-optimal paths, which the runs' overlay does not (cganrrt eval --guidance truth), and it is a
# function of the input. A problem the lattice cannot solve is drawn again, so a few problems
# differ from configs/datagen_car.yaml's.
#   cganrrt datagen --config configs/datagen_car_lattice.yaml --out data/car_lattice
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
  source: lattice
  lattice_slack: 0.05
  headings: true  # the corridor's heading bins beside each sample, for a heading model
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
