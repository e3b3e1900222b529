name: bad
world: {bounds: [0, 0, 10, 10]}
goal:
  rect: [11, 11, 12, 12]
