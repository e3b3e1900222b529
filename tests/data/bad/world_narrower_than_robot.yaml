name: narrow
world: {ascii: {cell: 0.1, rows: "G..S"}}
macro_states: {uniform: [1, 1]}
