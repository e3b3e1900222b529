name: bad
world:
  bounds: [0, 0, 10, 10]
  walls:
    - segment: [[0, 7], [3, 7]]
      thickness: 0.3
    - segment: [[3, 7], [3, 10]]
      thickness: 0.3
goal: {rect: [0, 9, 1, 10]}
start:
  points: [[5, 5]]
