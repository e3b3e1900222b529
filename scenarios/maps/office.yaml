# An office of corridors and small rooms, 20 m x 12 m, none of its walls on a block line of uniform
# macro-states: five offices above a corridor 1.6 m wide, four below it (one open-plan with two doors), doors
# 1 m wide, walls 0.1 m thin. The goal is in the top-left office. A 0.1 m lattice (200 x 120 cells) and
# macro-states derived from the map.
name: office
seed: 21
world:
  bounds: [0.0, 0.0, 20.0, 12.0]
  walls:
    # The corridor's lower wall (y 5.2-5.3), doors into the bottom rooms at x 1.8-2.8, 6.4-7.4, 10.6-11.6,
    # 15.9-16.9 and 18.4-19.4 (the open-plan room has two).
    - rect: [0.0, 5.2, 1.8, 5.3]
    - rect: [2.8, 5.2, 6.4, 5.3]
    - rect: [7.4, 5.2, 10.6, 5.3]
    - rect: [11.6, 5.2, 15.9, 5.3]
    - rect: [16.9, 5.2, 18.4, 5.3]
    - rect: [19.4, 5.2, 20.0, 5.3]
    # The corridor's upper wall (y 6.9-7.0), doors into the top offices at x 2.3-3.3, 5.3-6.3, 9.2-10.2,
    # 13.0-14.0 and 17.1-18.1.
    - rect: [0.0, 6.9, 2.3, 7.0]
    - rect: [3.3, 6.9, 5.3, 7.0]
    - rect: [6.3, 6.9, 9.2, 7.0]
    - rect: [10.2, 6.9, 13.0, 7.0]
    - rect: [14.0, 6.9, 17.1, 7.0]
    - rect: [18.1, 6.9, 20.0, 7.0]
    # Walls between the top offices.
    - rect: [3.7, 7.0, 3.8, 12.0]
    - rect: [7.9, 7.0, 8.0, 12.0]
    - rect: [11.6, 7.0, 11.7, 12.0]
    - rect: [15.3, 7.0, 15.4, 12.0]
    # Walls between the bottom rooms; the last one (x 13.9 to 20) is open-plan.
    - rect: [4.6, 0.0, 4.7, 5.2]
    - rect: [9.3, 0.0, 9.4, 5.2]
    - rect: [13.9, 0.0, 14.0, 5.2]
    # Furniture: desks in two offices, a cabinet in the open plan, a meeting table.
    - rect: [1.1, 9.6, 2.6, 10.4]
    - rect: [12.4, 8.3, 14.6, 9.1]
    - rect: [16.2, 1.4, 18.9, 2.1]
    - rect: [6.1, 1.7, 7.9, 3.3]
goal:
  rect: [0.2, 10.8, 1.2, 11.8]
start:
  random: free
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
discretisation:
  lattice: square8
  cells: [200, 120]
macro_states:
  auto: {target: 24}
experiment:
  runs: 4
  episodes: 300
  block: 20
  final_window: 50
output: {dir: results/office}
variants:
  - {name: planner, learning: {algorithm: planner}}
  - {name: cfq-auto, learning: {algorithm: cfq}}
