# The house geometry, shared by every scenario built on it (include: house/base.yaml).
name: house
world:
  bounds: [0.0, 0.0, 10.0, 10.0]
  walls:
    # Outer walls.
    - rect: [0.0, 0.0, 10.0, 0.1]
    - rect: [0.0, 9.9, 10.0, 10.0]
    - rect: [0.0, 0.0, 0.1, 10.0]
    - rect: [9.9, 0.0, 10.0, 10.0]
    # x = 5: between the left rooms and the right rooms, doorways at y 1-2 and y 7-8.
    - rect: [4.9, 0.0, 5.1, 1.0]
    - rect: [4.9, 2.0, 5.1, 7.0]
    - rect: [4.9, 8.0, 5.1, 10.0]
    # y = 5, left: between the bedroom (bottom) and the living room with the goal (top), doorway at x 2.9-3.9.
    - rect: [0.0, 4.9, 2.9, 5.1]
    - rect: [3.9, 4.9, 5.0, 5.1]
    # y = 5, right: between the kitchen (bottom) and the study (top), doorway at x 8.5-9.5.
    - rect: [5.0, 4.9, 8.5, 5.1]
    - rect: [9.5, 4.9, 10.0, 5.1]
    # y = 2.5, right: a closet wall into the kitchen.
    - rect: [6.5, 2.4, 10.0, 2.6]
    # Furniture: a sofa in the living room, a bed in the bedroom, a table in the study, a column in the kitchen.
    - rect: [1.0, 6.4, 2.2, 7.2]
    - rect: [0.6, 1.0, 2.0, 2.0]
    - rect: [6.2, 7.8, 7.0, 8.8]
    - rect: [8.2, 3.4, 8.8, 4.0]
  ground:
    friction: 0.8
goal:
  rect: [0.0, 9.0, 1.0, 10.0]
start:
  random: free
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
  dt: 0.0166667
discretisation:
  lattice: square8
  cells: [100, 100]
  hold: until_transition
  max_interval: 1.0
macro_states:
  uniform: [4, 4]
