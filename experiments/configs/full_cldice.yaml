# full_b3 with a topology term: the same start (runs/full_b2/best.pt, the default model's
# weights), schedule and seed, plus clDice (train.lambda_cldice, gan::cldice_loss: Shit et al.,
# CVPR 2021), which charges a region broken across a corridor by the stretch of centre line it
# loses rather than by its area, the error behind the maze family's misses. The A/B is then
# full_b3 versus this run, on the validation split, both calibrated:
#   PORT=29614 nohup experiments/continue_run.sh experiments/configs/full_cldice.yaml \
#     runs/full_b2/best.pt runs/full_cldice > runs/full_cldice.log 2>&1 &
# It replaces the default only if its calibrated validation connectivity beats both full_b2's
# 91.6% (models/default/calibrate.md) and full_b3's.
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
  epochs: 2
  epochs_decay: 4
  lr: 0.00005
  beta1: 0.5
  lambda_gan: 0
  bce_pos_weight: 4
  lambda_dice: 1
  lambda_cldice: 1
  cldice_iterations: 10
  cldice_pool: 2
  threads: 1
  loader_threads: 1
  val_samples: 128
  seed: 3
