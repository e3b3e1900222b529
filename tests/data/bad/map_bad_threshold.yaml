name: bad
world:
  map: support/map_bad_threshold.yaml
goal: {rect: [0, 0, 1, 1]}
