name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
discretisation:
  max_interval: 1e7
