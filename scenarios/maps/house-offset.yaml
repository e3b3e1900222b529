# The shipped house's plan with its walls moved off the 2.5 m lines of uniform 4 x 4 macro-states: the wall
# between left and right rooms at x 5.8, the room walls at y 6.3 (left) and 3.6 (right), the closet wall at
# y 1.7. The goal is the top-left corner, as in the house.
name: house-offset
seed: 41
world:
  bounds: [0.0, 0.0, 10.0, 10.0]
  walls:
    - rect: [0.0, 0.0, 10.0, 0.1]
    - rect: [0.0, 9.9, 10.0, 10.0]
    - rect: [0.0, 0.0, 0.1, 10.0]
    - rect: [9.9, 0.0, 10.0, 10.0]
    # x = 5.8, doorways at y 1.1-2.1 and y 7.4-8.4.
    - rect: [5.7, 0.0, 5.9, 1.1]
    - rect: [5.7, 2.1, 5.9, 7.4]
    - rect: [5.7, 8.4, 5.9, 10.0]
    # y = 6.3, left, doorway at x 3.3-4.3.
    - rect: [0.0, 6.2, 3.3, 6.4]
    - rect: [4.3, 6.2, 5.8, 6.4]
    # y = 3.6, right, doorway at x 8.6-9.6.
    - rect: [5.8, 3.5, 8.6, 3.7]
    - rect: [9.6, 3.5, 10.0, 3.7]
    # y = 1.7, right: a closet wall.
    - rect: [7.2, 1.6, 10.0, 1.8]
    # Furniture.
    - rect: [1.3, 7.4, 2.5, 8.2]
    - rect: [0.9, 1.4, 2.3, 2.4]
    - rect: [6.7, 8.1, 7.5, 9.1]
    - rect: [8.3, 4.9, 8.9, 5.5]
goal:
  rect: [0.0, 9.0, 1.0, 10.0]
start:
  random: free
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
discretisation:
  lattice: square8
  cells: [100, 100]
macro_states:
  auto: {target: 24}
experiment:
  runs: 4
  episodes: 300
  block: 20
  final_window: 50
output: {dir: results/house-offset}
variants:
  - {name: planner, learning: {algorithm: planner}}
  - {name: cfq-auto, learning: {algorithm: cfq}}
