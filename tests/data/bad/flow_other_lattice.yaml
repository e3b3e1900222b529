name: bad
world: {bounds: [0, 0, 4, 4]}
goal: {rect: [3, 3, 4, 4]}
discretisation: {cells: [4, 4]}
macro_states: {uniform: [1, 1]}
learning:
  flow: {source: file, file: support/flow_2x2.txt}
