name: bad
world: {map: support/map_default_free_above_occupied.yaml}
goal: {rect: [0, 0, 1, 1]}
