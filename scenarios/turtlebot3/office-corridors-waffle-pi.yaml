# The office-corridors study floor on the Box2D world (scenarios/floors/box2d/office-corridors.yaml: CFQ, planner, planner-ground,
# 300 episodes) with a TurtleBot3 waffle pi (robot.preset; docs/physics.md).
include: ../floors/box2d/office-corridors.yaml
robot: {preset: turtlebot3_waffle_pi}
output: {dir: results/turtlebot3/office-corridors-waffle-pi}
