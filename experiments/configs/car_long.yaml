# The car model's recipe (configs/car.yaml) trained twice as long: its validation IoU still rose at
# its last epoch (0.388 to 0.394), so 20 epochs at 2e-4 and 12 of linear decay instead of 10 and
# 6, from scratch on the same 4,000 maps; everything else is configs/car.yaml's. Trained,
# calibrated on the validation split and compared with the bundled model there by
#   CAR_CONFIG=experiments/configs/car_long.yaml CAR_RUN=runs/car_long \
#     CAR_RESULTS=results/car_long CAR_UNTIL=calibrate experiments/car_model.sh
# It replaces models/car only if its calibrated validation connectivity beats the bundled model's
# 61.5% (models/car/calibrate.md).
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
  data: data/car
  batch_size: 4
  epochs: 20
  epochs_decay: 12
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
