name: bad
world: {bounds: [0, 0, 1, 1]}
goal: {rect: [0, 0.5, 0.5, 1]}
discretisation: {cells: [4, 4]}
macro_states:
  auto: {target: 17}
