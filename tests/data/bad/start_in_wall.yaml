name: bad
world:
  bounds: [0, 0, 10, 10]
  walls:
    - rect: [4, 4, 6, 6]
goal: {rect: [0, 9, 1, 10]}
start:
  points:
    - [1, 1]
    - [5, 5]
