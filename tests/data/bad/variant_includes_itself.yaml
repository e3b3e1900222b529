name: self
world: {bounds: [0, 0, 1, 1]}
goal: {rect: [0, 0, 0.5, 0.5]}
variants:
  - {name: a, include: variant_includes_itself.yaml}
