# The paper's Figure 11: Q-learning on the 100 x 100 lattice against on-line CFQ-Learning (the flow learnt while learning) on four
# macro-state discretisations of the house (16, 36, 64 and 100 macro-states), on the grid world, with the paper's
# parameters (base.yaml). Regenerate with:  ./build/cfq run scenarios/paper/fig11.yaml
name: fig11
include: base.yaml
output: {dir: results/paper/fig11}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
  - {name: cfq-online-36, include: ../house/macro-36.yaml, learning: {algorithm: cfq-online}}
  - {name: cfq-online-64, include: ../house/macro-64.yaml, learning: {algorithm: cfq-online}}
  - {name: cfq-online-100, include: ../house/macro-100.yaml, learning: {algorithm: cfq-online}}
