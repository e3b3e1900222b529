# The slam-house study floor on the Box2D world (scenarios/floors/box2d/slam-house.yaml: CFQ, planner, planner-ground,
# 300 episodes) with a TurtleBot3 waffle pi (robot.preset; docs/physics.md).
include: ../floors/box2d/slam-house.yaml
robot: {preset: turtlebot3_waffle_pi}
output: {dir: results/turtlebot3/slam-house-waffle-pi}
