name: bad
world:
  ascii:
    cell: 1.0
    rows: |
      #####
      #G..#
      #.x.#
      #####
