# The tiny model over 5 epochs, for the SIGKILL-and-resume test (tests/apps/kill_resume.sh).
model:
  image_size: 64
  ngf: 4
  ndf: 4
  levels: 6
  d_layers: 3
train:
  data: data/tiny
  batch_size: 2
  epochs: 3
  epochs_decay: 2
  threads: 1
  loader_threads: 1
  val_samples: 4
  sample_images: 2
