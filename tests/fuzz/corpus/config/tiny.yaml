# A 64 px model small enough for the tests (seconds per epoch on one core).
model:
  image_size: 64
  ngf: 4
  ndf: 4
  levels: 6
  d_layers: 3
train:
  data: data/tiny
  batch_size: 2
  epochs: 1
  epochs_decay: 1
  threads: 1
  loader_threads: 1
  val_samples: 4
  sample_images: 2
