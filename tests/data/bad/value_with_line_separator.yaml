name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
robot:
  radius: "x yz"
