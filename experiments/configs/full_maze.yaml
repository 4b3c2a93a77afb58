# full_b2 (the default model) continued on maze-weighted data: the maze family is where its region
# fails (validation connectivity 80.1% against 97.6% and 97.0% on rectangles and walls,
# models/default/calibrate.md). The paper dataset's 12,000 training maps plus 8,000 more mazes
# (experiments/configs/datagen_maze_extra.yaml, another seed), so mazes are 60% of the samples
# instead of 36%. Starts from runs/full_b2/best.pt (--init: a fresh optimiser and schedule), trains
# 1 epoch at 5e-5 and 2 of linear decay (60,000 samples, about as many as full_b2's 6 epochs),
# keeping the epoch whose region connects best on the validation maps; the threshold is then
# calibrated on the paper dataset's validation split like the default model's:
#   cganrrt datagen --config experiments/configs/datagen_maze_extra.yaml --out data/maze_extra
#   PORT=29614 nohup experiments/continue_run.sh experiments/configs/full_maze.yaml \
#     runs/full_b2/best.pt runs/full_maze > runs/full_maze.log 2>&1 &
# It replaces the default only if its calibrated validation connectivity beats full_b2's 91.6%.
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  head: probability
train:
  data: data/paper
  extra_train: [data/maze_extra]
  batch_size: 4
  epochs: 1
  epochs_decay: 2
  lr: 0.00005
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  val_samples: 128
  select_by: connectivity
  seed: 4
