name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
physics:
  dt: 1e-9
