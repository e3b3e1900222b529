# CFQ's N_TF^min (Definition 1: how far from obstacles the compulsory flow takes control) against the flow's
# discount of Eq. 5, on the grid house: every pair is a variant of its own, named after its values
# (docs/algorithms.md reports what the sweep shows). cfq run writes sweep.csv and figures/sweep.png.
name: sweep-n-min
include: ../house/base.yaml
physics: {backend: grid}
learning: {algorithm: cfq}
experiment:
  runs: 20
  episodes: 3000
  block: 50
  final_window: 500
  reference: {optimal: true}
output: {dir: results/sweeps/n_min}
sweep:
  learning.flow.n_min: [2, 5, 10, 17, 30, 60]
  learning.flow.gamma: [0.9, 0.97, 0.99]
