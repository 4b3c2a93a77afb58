# Model experiment (c), targets: the baseline pilot (pilot_a_baseline.yaml) trained
# to draw the focal corridor of each input (cells with d_s + d_g <= 1.1 d*, exact grid distances,
# computed from the input when a pair is loaded) instead of the union of the dataset's 50 RRT
# paths. Slack 0.1 gives the corridor the paper target's area on validation maps (20.1% of the
# free space against 21.3%; docs/gan.md), so the two targets differ in shape, not in size.
# Everything else as in the baseline (3,000 maps, 11 epochs, 2 ranks x 1 thread); compared with it
# on the validation split only.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_c_focal.yaml --out runs/pilot_c & done
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
train:
  data: data/paper
  batch_size: 4
  epochs: 8
  epochs_decay: 3
  lr: 0.0002
  beta1: 0.5
  lambda_l1: 100
  threads: 1
  loader_threads: 1
  max_train_samples: 3000
  target: focal
  focal_slack: 0.1
  val_samples: 128
