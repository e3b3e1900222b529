# The slippery study's normal ground (scenarios/slippery/normal.yaml) with a TurtleBot3 waffle pi
# (robot.preset; docs/physics.md): CFQ against both lattice planners, 400 episodes. On oil (mu 0.05, 0.49 m/s^2 of
# grip) the robot's turns at speed skid: compare with ./build/cfq compare on the two files.
include: ../slippery/normal.yaml
name: normal-waffle-pi
robot: {preset: turtlebot3_waffle_pi}
experiment: {max_steps: 20000}
output: {dir: results/turtlebot3/normal-waffle-pi}
# CFQ's macro-states derived from the map (macro_states.auto, as on a user's floor; docs/algorithms.md, D6) and the
# preset's three turn rates (five, as the burger's files give it, were no faster on these grounds and slower on the
# floors). The planners have no macro-states.
macro_states: {uniform: null, auto: {}}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
