name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
variants:
  - {name: a, learning: {algorithm: q}}
  - {name: a, learning: {algorithm: cfq}}
