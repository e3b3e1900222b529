name: bad
world:
  map: support/map_not_an_image.yaml
goal: {rect: [0, 0, 1, 1]}
