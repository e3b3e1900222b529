# A flow file of the same 4 x 4 lattice made on the open room (support/flow_4x4_open.txt, cfq flow): this
# room has a wall, so the flow is for another map.
name: bad
world:
  bounds: [0, 0, 4, 4]
  walls: [{rect: [1, 1, 2, 2]}]
goal: {rect: [3, 3, 4, 4]}
physics: {backend: grid}
discretisation: {cells: [4, 4]}
macro_states: {uniform: [1, 1]}
learning:
  flow: {source: file, file: support/flow_4x4_open.txt}
