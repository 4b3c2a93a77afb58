# Trains the paper-faithful CPU model (models/paper_cpu) longer: start from the 10-epoch configs/cpu.yaml run with
#   cganrrt train --config configs/cpu_continue.yaml --init RUN/checkpoint.pt --out RUN2
# and go on for 12 more epochs (6 at the initial rate, 6 decaying), validating on 300 maps and
# exporting the epoch with the best connectivity test (the paper's headline metric), not IoU.
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
train:
  data: data/paper
  batch_size: 4
  epochs: 6
  epochs_decay: 6
  lr: 0.0002
  beta1: 0.5
  lambda_l1: 100
  threads: 2
  loader_threads: 2
  val_samples: 300
  select_by: connectivity
  seed: 2
