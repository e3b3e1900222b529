name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
discretisation: {cells: [100, 100]}
macro_states:
  auto: {target: 0}
