# The slippery study's normal ground (scenarios/slippery/normal.yaml) with a TurtleBot3 waffle pi
# (robot.preset; docs/physics.md): CFQ against both lattice planners, 400 episodes. On oil (mu 0.05, 0.49 m/s^2 of
# grip) the robot's turns at speed skid: compare with ./build/cfq compare on the two files.
include: ../slippery/normal.yaml
name: normal-waffle-pi
robot: {preset: turtlebot3_waffle_pi}
experiment: {max_steps: 20000}
output: {dir: results/turtlebot3/normal-waffle-pi}
# Sixteen orientation sectors and, for CFQ, seven turn rates (full, half and a quarter each way), with which it
# steers in proportion to the heading error (docs/algorithms.md, D7): at the waffle pi's 1.82 rad/s and Nav2's
# 3.2 rad/s^2 a full turn takes 0.57 s to start or stop, longer than a 45-degree sector lasts. The planners keep
# the preset's three turn rates, with which they are fastest; sixteen sectors make them faster too.
discretisation: {headings: 16}
# CFQ's macro-states derived from the map (macro_states.auto, as on a user's floor; docs/algorithms.md, D6). The
# planners have no macro-states.
macro_states: {uniform: null, auto: {}}
variants:
  - {name: cfq, learning: {algorithm: cfq}, robot: {commands: {turn_rates: [-1, -0.5, -0.25, 0, 0.25, 0.5, 1]}}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
