name: bad
world:
  map: support/map_without_image.yaml
goal: {rect: [0, 0, 1, 1]}
