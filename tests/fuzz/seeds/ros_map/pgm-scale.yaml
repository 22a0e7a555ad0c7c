image: map.pgm
mode: scale
resolution: 0.1
origin: [0, 0, 0]
negate: 1
occupied_thresh: 0.5
free_thresh: 0.1
