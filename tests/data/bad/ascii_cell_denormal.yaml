name: bad
world: {ascii: {cell: 5e-324, rows: "G..S"}}
