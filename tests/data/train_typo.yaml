model:
  ngff: 4
