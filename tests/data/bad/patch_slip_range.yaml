name: bad
world:
  bounds: [0, 0, 10, 10]
  ground:
    patches:
      - name: oil
        rect: [2, 2, 4, 4]
        slip: -0.5
goal: {rect: [0, 9, 1, 10]}
