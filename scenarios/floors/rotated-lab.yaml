# A lab rotated by 25 degrees in a SLAM map: rooms off a 1.6 m corridor, 0.8 m doors, unknown around.
# Written by tools/dev/make_floors.py; the floors study: docs/maps.md.
name: rotated-lab
seed: 3
world:
  map: rotated-lab-map.yaml
goal:
  rect: [20.80, 12.09, 22.00, 13.29]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [140, 120]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/rotated-lab}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
