# A 64 px car model small enough for the tests, for tests/data/datagen_car_64.yaml's cars.
model:
  image_size: 64
  ngf: 4
  ndf: 4
  levels: 6
  disc_radius: 2.5
  head: probability
  vehicle:
    motions: [dubins, reeds-shepp]
    turning_radius_min: 3
    turning_radius_max: 6
    robot_radius: 1
    heading_length: 3
train:
  data: data/car64
  batch_size: 2
  epochs: 1
  epochs_decay: 0
  lambda_gan: 0
  threads: 1
  loader_threads: 1
  val_samples: 2
  sample_images: 1
