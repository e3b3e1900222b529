name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
discretisation: {cells: [10, 10]}
macro_states:
  rects:
    - [0, 0, 6, 10]
    - [4, 0, 10, 10]
