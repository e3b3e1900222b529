name: bad
world:
  bounds: [0, 0, 10, 10]
  ground:
    patches:
      - name: oil
        friction: 0.05
goal: {rect: [0, 9, 1, 10]}
