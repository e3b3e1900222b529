include: ../include_cycle.yaml
world: {bounds: [0, 0, 10, 10]}
