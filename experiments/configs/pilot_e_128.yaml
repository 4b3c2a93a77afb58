# Model experiment (e), resolution: a 128x128 generator at twice the baseline's width
# (ngf and ndf 32, 7 levels), about the same training cost per sample, trained on the same layouts
# generated at 128 px (data/paper128: cganrrt datagen --config configs/datagen.yaml --maps 3000
# --size 128, every length halved: walls stay at least 2 px, discs of radius 2.5). It plans on
# 256 px maps through the model view: reduced with any-obstacle (max) pooling, so that walls never
# vanish, and its region mapped back. Everything else as in the baseline (3,000 maps, 11 epochs,
# 2 ranks x 1 thread); compared with it on the 256 px validation split only.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_e_128.yaml --out runs/pilot_e & done
model:
  image_size: 128
  ngf: 32
  ndf: 32
  levels: 7
  d_layers: 3
  disc_radius: 2.5
train:
  data: data/paper128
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
