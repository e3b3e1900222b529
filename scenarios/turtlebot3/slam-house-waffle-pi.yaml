# The slam-house study floor on the Box2D world (scenarios/floors/box2d/slam-house.yaml: CFQ, planner, planner-ground,
# 300 episodes) with a TurtleBot3 waffle pi (robot.preset; docs/physics.md).
include: ../floors/box2d/slam-house.yaml
robot: {preset: turtlebot3_waffle_pi}
output: {dir: results/turtlebot3/slam-house-waffle-pi}
# Cells of 0.1 m instead of the floor's 0.2: the waffle pi is 0.44 m across, and a door of 0.8 m leaves 0.36 m
# of play, too little for a primitive that must be clear from anywhere in a 0.2 m cell and sector (D2), so
# that doors closed (docs/algorithms.md, "the waffle pi's cells"). The burger keeps the floor's cells.
discretisation: {cells: [180, 140], headings: 16}
# Sixteen orientation sectors and, for CFQ, seven turn rates (full, half and a quarter each way), with which it
# steers in proportion to the heading error (docs/algorithms.md, D7). The planners keep the preset's three turn
# rates, with which they are fastest; sixteen sectors make them faster too.
variants:
  - {name: cfq, learning: {algorithm: cfq}, robot: {commands: {turn_rates: [-1, -0.5, -0.25, 0, 0.25, 0.5, 1]}}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
