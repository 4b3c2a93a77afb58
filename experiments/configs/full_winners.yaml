# The full run: the pilots that won on the validation split, together, on all 12,000
# training maps: (b) the one-channel probability head trained without the GAN loss (BCE with
# positives weighted 4 + Dice; +9.6 points of connectivity, maze +16.9, over the baseline pilot),
# (e) the 128 px generator at twice the width (ngf 32, 7 levels; +5.2, maze +12.7) and (d) the
# extra input channels (start and goal distances, clearance, coordinates; +1.6). The schedule is
# configs/cpu.yaml's (6 epochs + 4 of decay), as 2 ranks x 1 thread; the epoch kept is the one with
# the best validation connectivity (256 validation maps per epoch). Trains on data/paper128_full:
#   cganrrt datagen --config configs/datagen.yaml --size 128 --out data/paper128_full
#   experiments/train_local.sh experiments/configs/full_winners.yaml runs/full_winners
# It is compared with the default model (experiments/configs/full_b.yaml) on the 256 px validation split
# (cganrrt eval --data data/paper --splits val --model runs/full_winners/gen.pt --grid 0).
model:
  image_size: 128
  ngf: 32
  ndf: 32
  levels: 7
  d_layers: 3
  disc_radius: 2.5
  input_start_goal: true
  input_clearance: true
  input_coords: true
  head: probability
train:
  data: data/paper128_full
  batch_size: 4
  epochs: 6
  epochs_decay: 4
  lr: 0.0002
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  val_samples: 256
  select_by: connectivity
