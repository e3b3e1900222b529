# The paper's Figure 10: Q-learning on the 100 x 100 lattice against CFQ-Learning (the flow computed off-line) on four
# macro-state discretisations of the house (16, 36, 64 and 100 macro-states), on the grid world, with the paper's
# parameters (base.yaml). Regenerate with:  ./build/cfq run scenarios/paper/fig10.yaml
name: fig10
include: base.yaml
output: {dir: results/paper/fig10}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: cfq-16, learning: {algorithm: cfq}}
  - {name: cfq-36, include: ../house/macro-36.yaml, learning: {algorithm: cfq}}
  - {name: cfq-64, include: ../house/macro-64.yaml, learning: {algorithm: cfq}}
  - {name: cfq-100, include: ../house/macro-100.yaml, learning: {algorithm: cfq}}
