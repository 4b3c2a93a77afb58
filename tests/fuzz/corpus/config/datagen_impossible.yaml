problem:
  min_distance: 5000
