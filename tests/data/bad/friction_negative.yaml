name: bad
world:
  bounds: [0, 0, 10, 10]
  ground:
    friction: -0.1
goal: {rect: [0, 9, 1, 10]}
