# The car model: the default model's recipe (the U-Net at ngf 16 with the one-channel probability
# head, BCE + soft Dice, no discriminator) on the car dataset of configs/datagen_car_lattice.yaml
# (the lattice corridor's truth; configs/datagen_car.yaml's RRT runs are the other), with the car
# as two input planes (its turning radius in 8-32 px and its motion). One model serves Dubins and
# Reeds-Shepp cars of every radius in that range. The bundled car model is this run trained 12
# epochs longer (models/car/README.md).
#   cganrrt datagen --config configs/datagen_car_lattice.yaml --out data/car_lattice --splits train,val
#   experiments/train_local.sh configs/car.yaml runs/car   (2 ranks x 1 thread, as the default model)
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
