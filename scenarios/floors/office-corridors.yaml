# An office floor: two corridors (1.4 m and 2.0 m) with offices off both sides, doors 0.8-1.0 m.
# Written by tools/dev/make_floors.py; the floors study: docs/maps.md.
name: office-corridors
seed: 3
world:
  map: office-corridors-map.yaml
goal:
  rect: [26.90, 13.40, 28.10, 14.60]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [150, 80]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/office-corridors}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
