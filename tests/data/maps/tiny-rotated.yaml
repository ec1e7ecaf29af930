image: tiny.pgm
resolution: 0.5
origin: [3.0, 1.0, 1.5707963267948966]
