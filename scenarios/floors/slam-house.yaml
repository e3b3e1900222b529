# A furnished house as a SLAM scan leaves it: doors 0.7-0.9 m, furniture, unknown outside.
# Written by tools/dev/make_floors.py; the floors study: docs/maps.md.
name: slam-house
seed: 3
world:
  map: slam-house-map.yaml
goal:
  rect: [14.90, 10.90, 16.10, 12.10]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [90, 70]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/slam-house}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
