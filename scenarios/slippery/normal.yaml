# The slippery-ground study (docs/slippery.md), normal ground: the house on the Box2D world with the floor's mu 0.8
# everywhere, four learners and the planner baseline (shortest path on the lattice + a tracking controller, knowing
# the map but not the ground). Compare with oil.yaml:
#   ./build/cfq compare scenarios/slippery/normal.yaml scenarios/slippery/oil.yaml
name: normal
seed: 11
include: ../house/base.yaml
experiment:
  runs: 4
  episodes: 400
  block: 20
  final_window: 100
output: {dir: results/slippery/normal}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: coarse-q-16, learning: {algorithm: coarse-q}}
  - {name: cfq-16, learning: {algorithm: cfq}}
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
  - {name: planner, learning: {algorithm: planner}}
