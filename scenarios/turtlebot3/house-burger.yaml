# The house (scenarios/house/base.yaml) with a TurtleBot3 burger (robot.preset: its published radius, speed
# and turn rate, Nav2's acceleration limits; docs/physics.md): CFQ against both lattice planners, 300 episodes.
name: house-burger
seed: 7
include: ../house/base.yaml
robot: {preset: turtlebot3_burger}
experiment: {runs: 4, episodes: 300, block: 20, final_window: 50, max_steps: 20000}
output: {dir: results/turtlebot3/house-burger}
# CFQ's macro-states derived from the map (macro_states.auto, as on a user's floor) and five turn rates (full and half
# each way), with which it steers in proportion to the heading error (docs/algorithms.md, D6); the planners keep the
# preset's three, with which they are fastest. The planners have no macro-states.
macro_states: {uniform: null, auto: {}}
variants:
  - {name: cfq, learning: {algorithm: cfq}, robot: {commands: {turn_rates: [-1, -0.5, 0, 0.5, 1]}}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
