model:
  image_size: 200
