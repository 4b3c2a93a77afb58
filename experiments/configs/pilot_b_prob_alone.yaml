# Model experiment (b), the head: the baseline pilot (pilot_a_baseline.yaml) with a
# one-channel output, the per-pixel probability that a pixel is on the target's paths (sigmoid),
# trained with BCE (positives weighted 4, about the free space's ratio of non-path to path
# pixels) + Dice, without the GAN loss (lambda_gan 0: G alone, no discriminator).
# The region is p >= a threshold the trainer chooses on the validation samples each epoch (best
# IoU of 0.1 ... 0.9); gen.pt carries it. Everything else as in the baseline (3,000 maps,
# 11 epochs, 2 ranks x 1 thread); compared with it on the validation split only.
#   for r in 0 1; do RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29500 nice -n 19 \
#     cganrrt train --config experiments/configs/pilot_b_prob_alone.yaml --out runs/pilot_b_alone & done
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
  epochs: 8
  epochs_decay: 3
  lr: 0.0002
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  threads: 1
  loader_threads: 1
  max_train_samples: 3000
  val_samples: 128
