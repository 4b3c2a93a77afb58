image: ../ros/map.pgm
negate: 2
