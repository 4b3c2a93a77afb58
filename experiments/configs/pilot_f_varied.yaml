# Model experiment (f), varied layouts: the baseline pilot (pilot_a_baseline.yaml)
# trained on 3,000 maps of five families instead of three: the paper's rectangles, walls and maze
# plus indoor floor plans (rooms) and caves (data/varied: cganrrt datagen --config
# experiments/configs/datagen_varied.yaml --maps 3000 --out data/varied). Bug traps and blobs stay
# unseen. Scored on the paper's validation split (the original three families) like every pilot,
# and on its own validation split for the five.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_f_varied.yaml --out runs/pilot_f_varied & done
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
train:
  data: data/varied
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
