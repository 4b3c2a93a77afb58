# The full run of the pilots' winner alone: pilot (b) (pilot_b_prob_alone.yaml: the
# one-channel probability head trained with BCE, positives weighted 4, + Dice, without the GAN
# loss; +9.6 points of validation connectivity over the baseline pilot) on all 12,000 training
# maps with configs/cpu.yaml's schedule (6 epochs + 4 of decay) instead of 3,000 maps for 8 + 3.
# Everything else as in the pilot, including the epoch kept (best validation IoU), so that the
# difference is the data and the schedule. 2 ranks x 1 thread, about an hour on 2 cores:
#   experiments/train_local.sh experiments/configs/full_b.yaml runs/full_b
# It is compared with the default model (pilot b itself) on the validation split
# (cganrrt eval --data data/paper --splits val --model runs/full_b/gen.pt --grid 0).
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  head: probability
train:
  data: data/paper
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
  val_samples: 128
