name: bad
world:
  bounds: [0, 0, 2, 2]
  walls:
    - polygon: [[0.2, 1.0], [1.8, 1.0], [1.0, 1.003]]
goal: {rect: [0, 0, 0.5, 0.5]}
