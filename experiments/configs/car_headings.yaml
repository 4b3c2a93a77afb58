# The heading output compared on validation: experiments/configs/car_route_fields.yaml (the bundled
# car model's recipe, with the route fields) with core::kHeadingBins heading channels after the
# path probability (model.heading_output), trained on the lattice corridor's headings
# (configs/datagen_car_lattice.yaml's ground_truth.headings) on the bundled model's 1,000 maps,
# all else equal. experiments/car_headings.sh trains it and compares its headings with the flow.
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
  heading_output: true
train:
  data: data/car_headings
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
