maps: [1, 2]
