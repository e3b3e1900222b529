image: not_an_image.jpg
resolution: 0.5
origin: [0.0, 0.0, 0.0]
