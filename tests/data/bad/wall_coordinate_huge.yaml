name: bad
world:
  bounds: [0, 0, 10, 10]
  walls:
    - rect: [1, 1, 2, 3.5e38]
goal: {rect: [0, 9, 1, 10]}
