name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
physics: {backend: grid}
discretisation:
  cells: [20, 20]
  headings: 8
