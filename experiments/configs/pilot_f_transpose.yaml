# Model experiment (f), augmentation: the baseline pilot (pilot_a_baseline.yaml) with
# random transposes added to its flips, so that training sees all 8 symmetries of the square;
# everything else as in the baseline (3,000 maps, 11 epochs, 2 ranks x 1 thread).
# Compared with the baseline on the validation split only.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_f_transpose.yaml --out runs/pilot_f & done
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
  transpose: true
  val_samples: 128
