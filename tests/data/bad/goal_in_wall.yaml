name: bad
world:
  bounds: [0, 0, 10, 10]
  walls:
    - rect: [0, 8, 2, 10]
goal:
  rect: [0, 9, 1, 10]
