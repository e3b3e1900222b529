# A warehouse: shelf rows with 1.2-2.0 m aisles, pallets as clutter, an office behind a 1.0 m door.
# Written by tools/dev/make_floors.py; the floors study: docs/maps.md.
name: cluttered-warehouse
seed: 3
world:
  map: cluttered-warehouse-map.yaml
goal:
  rect: [25.40, 2.40, 26.60, 3.60]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [150, 100]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/cluttered-warehouse}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
