model:
  image_size: 256
  ngf: 16
  ndf: 16
  levels: 8
  d_layers: 3
  discriminator: "patch"
  dropout: 0.5
  dropout_at_inference: true
  batch_stats_at_inference: true
train:
  data: "/var/tmp/cganrrt/data/paper"
  batch_size: 4
  epochs: 6
  epochs_decay: 4
  lr: 2e-04
  beta1: 0.5
  beta2: 0.999
  lambda_l1: 100
  flip: true
  threads: 2
  loader_threads: 2
  seed: 1
  max_train_samples: 0
  val_samples: 64
  sample_images: 4
