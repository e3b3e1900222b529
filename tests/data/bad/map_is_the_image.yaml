name: bad
world:
  map: support/tiny.pgm
goal: {rect: [0, 9, 1, 10]}
