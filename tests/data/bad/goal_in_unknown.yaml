name: bad
world:
  map: support/unknown_corner.yaml
goal: {rect: [0, 1, 1, 2]}
discretisation: {cells: [4, 4]}
macro_states: {uniform: [1, 1]}
