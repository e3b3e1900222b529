# The cluttered-warehouse study floor on the Box2D world: CFQ against the planner that knows the ground, 300 episodes.
include: ../cluttered-warehouse.yaml
physics: {backend: box2d}
experiment: {runs: 4, episodes: 300, block: 20, max_steps: 5000, final_window: 50, reference: {optimal: false}}
output: {dir: results/floors/box2d/cluttered-warehouse}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
