name: bad
world:
  map: support/map_mode_unknown.yaml
goal: {rect: [0, 0, 1, 1]}
