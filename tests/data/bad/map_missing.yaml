name: bad
world:
  map: support/no_such_map.yaml
goal: {rect: [0, 9, 1, 10]}
