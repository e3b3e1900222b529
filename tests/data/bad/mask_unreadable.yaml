name: bad
world:
  bounds: [0, 0, 2, 2]
  ground:
    patches:
      - name: slow
        mask: {map: support/no_such_mask.yaml, values: [40, 60]}
goal: {rect: [0, 0, 1, 1]}
discretisation: {cells: [4, 4]}
macro_states: {uniform: [1, 1]}
