# The route fields compared on validation: configs/car.yaml (the bundled car model's recipe) with
# the start and goal grid distances over the shortest route, on the map grown by the car's
# footprint, as two more input channels (model.input_route_fields), all else equal: the same 4,000
# lattice-truth maps, 16 epochs, and the same calibration on data/car's validation split.
# experiments/car_route_fields.sh trains it and compares it with the run without them
# (runs/car_lattice, results/car_heading_strokes).
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  head: probability
  vehicle:
    motions: [dubins, reeds-shepp]
    turning_radius_min: 8
    turning_radius_max: 32
    robot_radius: 2
    heading_length: 8
  input_route_fields: true
train:
  data: data/car_lattice
  batch_size: 4
  epochs: 10
  epochs_decay: 6
  lr: 0.0002
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  flip: true
  threads: 1
  loader_threads: 1
  seed: 1
  val_samples: 128
  select_by: iou
  sample_images: 4
