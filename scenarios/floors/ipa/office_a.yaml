# office_a of the room-segmentation benchmark (Bormann et al., ICRA 2016), written by tools/dev/ipa_scenarios.py; the map is read from ../shared/maps/ipa (NOTICE.md there), beside the repository
name: ipa-office_a
seed: 3
world:
  map: ../../../../shared/maps/ipa/office_a-map.yaml
goal:
  rect: [55.90, 29.50, 57.10, 30.70]
start: {random: free}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [298, 171]}
macro_states: {auto: {}}
experiment: {runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {optimal: true}}
output: {dir: results/floors/ipa/office_a}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
