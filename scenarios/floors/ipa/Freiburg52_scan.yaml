# Freiburg52_scan of the room-segmentation benchmark (Bormann et al., ICRA 2016), written by tools/dev/ipa_scenarios.py; the map is read from ../shared/maps/ipa (NOTICE.md there), beside the repository
name: ipa-Freiburg52_scan
seed: 3
world:
  map: ../../../../shared/maps/ipa/Freiburg52_scan-map.yaml
goal:
  rect: [1.50, 1.70, 2.70, 2.90]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [161, 88]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/ipa/Freiburg52_scan}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
