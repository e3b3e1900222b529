# The office-corridors study floor on the Box2D world (scenarios/floors/box2d/office-corridors.yaml: CFQ, planner, planner-ground,
# 300 episodes) with a TurtleBot3 burger (robot.preset; docs/physics.md).
include: ../floors/box2d/office-corridors.yaml
robot: {preset: turtlebot3_burger}
output: {dir: results/turtlebot3/office-corridors-burger}
# CFQ with five turn rates (full and half each way; docs/algorithms.md, D6), the planners with the preset's three.
variants:
  - {name: cfq, learning: {algorithm: cfq}, robot: {commands: {turn_rates: [-1, -0.5, 0, 0.5, 1]}}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
