name: bad
world:
  bounds: [0, 0, 10, 10
goal: {rect: [0, 0, 1, 1]}
