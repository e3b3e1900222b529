# A loop of 1.5 m corridors around a central block (10 m x 8 m), the robot starting in the bottom-left corner
# and the goal high in the right corridor. Normal ground (mu 0.8) everywhere: the short way east along the
# bottom and north up the right corridor (about 11.9 m) is the best; the dry detour north, east along the top
# and down (about 15.2 m) is longer. A cliff (reset_to_start) ends the bottom corridor beyond the turn: on this
# ground the robot turns before it. The twin of loop-ice.yaml (docs/slippery.md):
#   ./build/cfq compare scenarios/slippery/routes/loop-normal.yaml scenarios/slippery/routes/loop-ice.yaml
name: loop-normal
seed: 13
world:
  bounds: [0.0, 0.0, 10.0, 8.0]
  walls:
    - rect: [0.0, 0.0, 10.0, 0.1]
    - rect: [0.0, 7.9, 10.0, 8.0]
    - rect: [0.0, 0.0, 0.1, 8.0]
    - rect: [9.9, 0.0, 10.0, 8.0]
    - rect: [1.6, 1.6, 8.0, 6.4]
  ground:
    friction: 0.8
    patches:
      - {name: cliff, rect: [9.3, 0.1, 9.9, 1.6], reset_to_start: true}
goal:
  rect: [8.0, 4.6, 9.9, 6.4]
start:
  points: [[0.85, 0.85]]
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
  dt: 0.0166667
discretisation:
  lattice: square8
  cells: [50, 40]
macro_states:
  auto: {target: 24}  # as measured in docs/slippery.md (the default target, auto, would give 125 at 3,000 episodes)
experiment:
  runs: 8
  episodes: 3000
  block: 50
  max_steps: 5000
  final_window: 250
output: {dir: results/slippery/loop-normal}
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
