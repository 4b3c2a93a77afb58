# The default CPU model: the paper's U-Net and PatchGAN at a quarter of the width (ngf 16), which
# trains to a useful quality on 2 CPU cores in about two hours (about 0.06 s per sample).
model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
train:
  data: data/paper
  batch_size: 4
  epochs: 6
  epochs_decay: 4
  lr: 0.0002
  beta1: 0.5
  lambda_l1: 100
  threads: 2
  loader_threads: 2
  val_samples: 64
