# The paper's model and schedule (pix2pix sizes): U-Net ngf 64, 8 levels, PatchGAN 70x70,
# batch size 1, 100 epochs at 2e-4 then 100 of linear decay. Meant for a GPU:
#   cganrrt train --config configs/paper.yaml --device cuda
model:
  image_size: 256
  ngf: 64
  ndf: 64
  levels: 8
  d_layers: 3
train:
  data: data/paper
  batch_size: 1
  epochs: 100
  epochs_decay: 100
  lr: 0.0002
  beta1: 0.5
  lambda_l1: 100
