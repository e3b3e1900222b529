# The shipped default: a 10 m x 10 m one-floor house with four rooms, doorways 1 m wide, furniture, and the goal in
# the top-left corner (the paper's Figure 2 task), on the Box2D world: a robot disc 0.3 m across commanded at 1 m/s
# through traction mu 0.8, a 100 x 100 square8 lattice (the S level) and 16 macro-states (the M level).
# `cfq run scenarios/house.yaml` compares the four learners in a few minutes' worth of learning, against the
# lattice planner that knows the ground; the paper's full experiments are in scenarios/paper/.
name: house
seed: 7
include: house/base.yaml
experiment:
  runs: 4
  episodes: 300
  block: 20
  final_window: 50
  max_steps: 20000
output: {dir: results/house}
variants:
  - {name: q-100x100, learning: {algorithm: q}}
  - {name: coarse-q-16, learning: {algorithm: coarse-q}}
  - {name: cfq-16, learning: {algorithm: cfq}}
  - {name: cfq-online-16, learning: {algorithm: cfq-online}}
  # The reference: the lattice planner that knows the ground (Box2D: its time to the goal is the report's "against").
  - {name: planner-ground, learning: {algorithm: planner-ground}}
