# Model experiment (d), inputs: the baseline pilot (pilot_a_baseline.yaml) with five
# channels beside the RGB input, all computed from it (gan::extra_input_channels): the Euclidean
# distance to the start and to the goal, the obstacle clearance (capped at 32 px), and the x and y
# coordinates. No search-derived channel: that would be the corridor baseline itself. The planner
# still hands the model an RGB image; gen.pt's metadata names the channels.
# Everything else as in the baseline (3,000 maps, 11 epochs, 2 ranks x 1 thread); compared with it
# on the validation split only.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_d_inputs.yaml --out runs/pilot_d & done
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  input_start_goal: true
  input_clearance: true
  input_coords: true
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
