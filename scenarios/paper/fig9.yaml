# The paper's Figure 9: Q-learning on the 100 x 100 lattice against Coarse Q-learning on four
# macro-state discretisations of the house (16, 36, 64 and 100 macro-states), on the grid world, with the paper's
# parameters (base.yaml). Regenerate with:  ./build/cfq run scenarios/paper/fig9.yaml
name: fig9
include: base.yaml
output: {dir: results/paper/fig9}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: coarse-q-16, learning: {algorithm: coarse-q}}
  - {name: coarse-q-36, include: ../house/macro-36.yaml, learning: {algorithm: coarse-q}}
  - {name: coarse-q-64, include: ../house/macro-64.yaml, learning: {algorithm: coarse-q}}
  - {name: coarse-q-100, include: ../house/macro-100.yaml, learning: {algorithm: coarse-q}}
