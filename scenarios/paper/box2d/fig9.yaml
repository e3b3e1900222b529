# Figure 9 on the Box2D world: the same house and variants as ../fig9.yaml, with the robot's continuous motion
# (a 0.3 m disc commanded at 1 m/s through traction mu 0.8), one decision per S-level step (until the cell
# changes). Fewer runs and episodes than the paper, to fit a workstation: 10 runs of 2,000 episodes, in blocks of 50.
# The flow of the CFQ variants is the exact flow of the lattice's grid model (docs/algorithms.md, reading F2).
# Regenerate with:  ./build/cfq run scenarios/paper/box2d/fig9.yaml
name: fig9-box2d
include: ../fig9.yaml
physics: {backend: box2d}
experiment:
  runs: 10
  episodes: 2000
  reference: {optimal: false, best_q: false}
output: {dir: results/paper/box2d/fig9, cache: ""}
