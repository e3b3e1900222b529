name: bad
goal: {rect: [0, 9, 1, 10]}
