# Narrow offices: 1-2 pixel walls, 0.6-0.7 m doors, a 1.2 m corridor, a wall at 30 degrees.
# Written by tools/dev/make_floors.py; the floors study: docs/maps.md.
name: narrow-offices
seed: 3
world:
  map: narrow-offices-map.yaml
goal:
  rect: [1.40, 9.90, 2.60, 11.10]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [100, 60]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/narrow-offices}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
