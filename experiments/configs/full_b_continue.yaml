# full_b (the default model's run) trained longer: its validation IoU still rose at its last
# epoch (0.585 to 0.591). Starts from runs/full_b's weights (--init: a fresh optimiser and
# schedule) and trains 6 more epochs on the same 12,000 maps, 2 at half the initial rate and 4 of
# linear decay, keeping the epoch with the best validation IoU as full_b did; the threshold is
# then calibrated on the validation split like the default model's. experiments/full_b_continue.sh
# runs it all, resumably:
#   nohup experiments/full_b_continue.sh > runs/full_b_continue.log 2>&1 &
# It replaces the default only if its calibrated validation connectivity beats full_b's 89.4%
# (models/default/calibrate.md).
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  head: probability
train:
  data: data/paper
  batch_size: 4
  epochs: 2
  epochs_decay: 4
  lr: 0.0001
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  val_samples: 128
  seed: 2
