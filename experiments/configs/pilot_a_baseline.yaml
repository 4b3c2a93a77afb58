# Model experiment (a), the baseline pilot: configs/cpu.yaml's model and schedule
# shape (the paper's pix2pix at ngf 16), on the first 3,000 training maps for a fixed budget of
# 11 epochs (8 + 3 of decay, about 30 minutes on 2 cores as 2 ranks x 1 thread, 2.4 steps/s).
# The other pilots change one thing each against this one; all are compared on the validation
# split only (cganrrt eval --splits val).
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_a_baseline.yaml --out runs/pilot_a & done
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
  val_samples: 128
