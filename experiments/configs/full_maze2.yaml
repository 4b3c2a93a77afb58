# full_maze (the default model) continued on a still larger share of mazes:
# full_maze's 20,000 maps plus 8,000 more mazes from a third seed, so mazes are 71% of the samples
# (36% in the paper dataset, 60% in full_maze's). full_maze gained along the whole validation
# sweep over full_b2, most on the maze (docs/experiments.md); this asks
# whether more of the same gains more. Starts from runs/full_maze/best.pt (--init: a fresh
# optimiser and schedule), 1 epoch at 5e-5 and 1 of linear decay (56,000 samples), keeping the
# epoch whose region connects best on the validation maps; then calibrated like the default:
#   cganrrt datagen --config experiments/configs/datagen_maze_extra.yaml --seed 17 \
#     --out data/maze_extra2
#   PORT=29615 nohup experiments/continue_run.sh experiments/configs/full_maze2.yaml \
#     runs/full_maze/best.pt runs/full_maze2 > runs/full_maze2.log 2>&1 &
# It replaces the default only if its calibrated validation connectivity beats full_maze's 93.0%.
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  head: probability
train:
  data: data/paper
  extra_train: [data/maze_extra, data/maze_extra2]
  batch_size: 4
  epochs: 1
  epochs_decay: 1
  lr: 0.00005
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  val_samples: 128
  select_by: connectivity
  seed: 5
