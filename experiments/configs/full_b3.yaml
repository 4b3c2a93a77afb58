# full_b2 (the default model: full_b trained 6 more epochs) continued once more, at half
# full_b2's rate: its validation IoU peaked at its 5th epoch (0.608) while its training loss still
# fell. Starts from runs/full_b2/best.pt (that epoch's weights; --init: a fresh optimiser and
# schedule) and trains 6 more epochs on the same 12,000 maps, 2 at 5e-5 and 4 of linear decay,
# keeping the epoch with the best validation IoU; the threshold is then calibrated on the
# validation split like the default model's:
#   PORT=29613 nohup experiments/continue_run.sh experiments/configs/full_b3.yaml \
#     runs/full_b2/best.pt runs/full_b3 > runs/full_b3.log 2>&1 &
# It replaces the default only if its calibrated validation connectivity beats full_b2's 91.6%
# (models/default/calibrate.md). With full_b's 10 and full_b2's 6 epochs, the model would have had
# 22 epochs, about 2.1 h of training.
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
  lr: 0.00005
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  val_samples: 128
  seed: 3
