name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
reward:
  time_cost: 1e308
