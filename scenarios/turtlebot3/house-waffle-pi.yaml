# The house (scenarios/house/base.yaml) with a TurtleBot3 waffle pi (robot.preset: its published radius, speed
# and turn rate, Nav2's acceleration limits; docs/physics.md): CFQ against both lattice planners, 300 episodes.
name: house-waffle-pi
seed: 7
include: ../house/base.yaml
robot: {preset: turtlebot3_waffle_pi}
experiment: {runs: 4, episodes: 300, block: 20, final_window: 50, max_steps: 20000}
output: {dir: results/turtlebot3/house-waffle-pi}
# CFQ's macro-states derived from the map (macro_states.auto, as on a user's floor; docs/algorithms.md, D6) and the
# preset's three turn rates (five, as the burger's files give it, were no faster on these grounds and slower on the
# floors). The planners have no macro-states.
macro_states: {uniform: null, auto: {}}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
