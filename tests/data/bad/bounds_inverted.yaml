name: bad
world:
  bounds: [10, 0, 0, 10]
goal: {rect: [0, 9, 1, 10]}
