# A room of 8 m x 6 m with two pillars, the robot starting at the west wall and the goal at the east wall.
# Normal ground (mu 0.8) everywhere: the straight way between the pillars (about 6.4 m) is the best. The twin
# of mud.yaml (docs/slippery.md):
#   ./build/cfq compare scenarios/slippery/routes/mud-normal.yaml scenarios/slippery/routes/mud.yaml
name: mud-normal
seed: 17
world:
  bounds: [0.0, 0.0, 8.0, 6.0]
  walls:
    - rect: [0.0, 0.0, 8.0, 0.1]
    - rect: [0.0, 5.9, 8.0, 6.0]
    - rect: [0.0, 0.0, 0.1, 6.0]
    - rect: [7.9, 0.0, 8.0, 6.0]
    - rect: [3.6, 0.1, 4.4, 0.5]
    - rect: [3.6, 5.5, 4.4, 5.9]
  ground:
    friction: 0.8
goal:
  rect: [7.2, 2.4, 7.9, 3.6]
start:
  points: [[0.8, 3.0]]
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
  dt: 0.0166667
discretisation:
  lattice: square8
  cells: [40, 30]
macro_states:
  auto: {target: 24}  # as measured in docs/slippery.md (the default target, auto, would give 125 at 3,000 episodes)
experiment:
  runs: 8
  episodes: 3000
  block: 50
  max_steps: 5000
  final_window: 250
output: {dir: results/slippery/mud-normal}
variants:
  # The planners learn nothing and the physics has no noise here: two runs of 300 episodes show their (constant)
  # episodes.
  - {name: planner, experiment: {runs: 2, episodes: 300}, learning: {algorithm: planner}}
  - {name: planner-ground, experiment: {runs: 2, episodes: 300}, learning: {algorithm: planner-ground}}
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: cfq-online, learning: {algorithm: cfq-online}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
  - {name: q, learning: {algorithm: q}}
  - {name: q-headings-8, discretisation: {headings: 8}, learning: {algorithm: q}}
