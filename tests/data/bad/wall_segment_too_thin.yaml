name: bad
world:
  bounds: [0, 0, 2, 2]
  walls:
    - {segment: [[0.5, 0.5], [1.5, 0.5]], thickness: 0.002}
goal: {rect: [0, 0, 0.5, 0.5]}
