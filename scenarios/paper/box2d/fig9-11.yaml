# Figures 9, 10 and 11 on the Box2D world in one experiment: Q-learning on the 100 x 100 lattice once, against
# Coarse Q (Fig. 9), CFQ-Learning (Fig. 10) and on-line CFQ-Learning (Fig. 11) on the house's 16, 36, 64 and 100
# macro-states, with the paper's parameters (../base.yaml) and the Box2D robot of fig9.yaml. Q-learning on S is
# most of the cost, so running it once for the three figures saves two thirds of it. docs/reproduction.md reports
# this file at 10 runs x 10,000 episodes (what one hour of a two-core machine allows):
#   ./build/cfq run scenarios/paper/box2d/fig9-11.yaml --runs 10 --episodes 10000 --out results/paper/box2d-10k
name: fig9-11-box2d
include: ../base.yaml
physics: {backend: box2d}
experiment:
  runs: 10
  episodes: 2000
  reference: {optimal: false, best_q: false}
output: {dir: results/paper/box2d/fig9-11, cache: ""}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: coarse-q-16, learning: {algorithm: coarse-q}}
  - {name: coarse-q-36, include: ../../house/macro-36.yaml, learning: {algorithm: coarse-q}}
  - {name: coarse-q-64, include: ../../house/macro-64.yaml, learning: {algorithm: coarse-q}}
  - {name: coarse-q-100, include: ../../house/macro-100.yaml, learning: {algorithm: coarse-q}}
  - {name: cfq-16, learning: {algorithm: cfq}}
  - {name: cfq-36, include: ../../house/macro-36.yaml, learning: {algorithm: cfq}}
  - {name: cfq-64, include: ../../house/macro-64.yaml, learning: {algorithm: cfq}}
  - {name: cfq-100, include: ../../house/macro-100.yaml, learning: {algorithm: cfq}}
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
  - {name: cfq-online-36, include: ../../house/macro-36.yaml, learning: {algorithm: cfq-online}}
  - {name: cfq-online-64, include: ../../house/macro-64.yaml, learning: {algorithm: cfq-online}}
  - {name: cfq-online-100, include: ../../house/macro-100.yaml, learning: {algorithm: cfq-online}}
