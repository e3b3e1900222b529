name: bad
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
physics: {backend: box2d}
discretisation: {cells: [20, 20], headings: 0}
