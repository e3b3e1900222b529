name: bad
world:
  bounds: [0, 0, 2, 2]
  walls:
    - rect: [1.0, 0.2, 1.002, 1.8]
goal: {rect: [0, 0, 0.5, 0.5]}
