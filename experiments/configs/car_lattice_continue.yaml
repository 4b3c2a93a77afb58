# The lattice-truth car model (experiments/car_truth.sh lattice, runs/car_lattice) trained longer:
# its validation IoU still rose at its last epoch (0.397 to 0.406). Starts from runs/car_lattice's
# best weights (--init: a fresh optimiser and schedule) and trains 12 more epochs on the same
# 4,000 maps, 4 at half the initial rate and 8 of linear decay; calibrated on data/car's
# validation split like its parent:
#   CALIBRATE_DATA=data/car PORT=29650 nohup experiments/continue_run.sh \
#     experiments/configs/car_lattice_continue.yaml runs/car_lattice/best.pt \
#     runs/car_lattice_continue > runs/car_lattice_continue.log 2>&1 &
# The union-truth model (experiments/car_truth.sh union) continues the same way, with
# runs/car_union/best.pt, runs/car_union_continue and --data data/car_union after them.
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
  epochs: 4
  epochs_decay: 8
  lr: 0.0001
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  flip: true
  threads: 1
  loader_threads: 1
  seed: 2
  val_samples: 128
  select_by: iou
  sample_images: 4
