image: tiny.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
occupied_thresh: 1.65
