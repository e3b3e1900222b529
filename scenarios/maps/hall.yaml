# An open hall with pillars, 16 m x 12 m: twelve pillars 0.5 m square in a 3.3 m grid, a counter across the
# upper half, none of them on a block line of uniform macro-states. The goal is in the top-right corner. A
# 0.1 m lattice (160 x 120 cells) and macro-states derived from the map.
name: hall
seed: 31
world:
  bounds: [0.0, 0.0, 16.0, 12.0]
  walls:
    - rect: [2.3, 2.1, 2.8, 2.6]
    - rect: [5.6, 2.1, 6.1, 2.6]
    - rect: [8.9, 2.1, 9.4, 2.6]
    - rect: [12.2, 2.1, 12.7, 2.6]
    - rect: [2.3, 5.4, 2.8, 5.9]
    - rect: [5.6, 5.4, 6.1, 5.9]
    - rect: [8.9, 5.4, 9.4, 5.9]
    - rect: [12.2, 5.4, 12.7, 5.9]
    - rect: [2.3, 8.7, 2.8, 9.2]
    - rect: [5.6, 8.7, 6.1, 9.2]
    - rect: [8.9, 8.7, 9.4, 9.2]
    - rect: [12.2, 8.7, 12.7, 9.2]
    # The counter.
    - rect: [3.7, 7.1, 10.3, 7.4]
goal:
  rect: [14.6, 10.6, 15.8, 11.8]
start:
  random: free
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
discretisation:
  lattice: square8
  cells: [160, 120]
macro_states:
  auto: {target: 24}
experiment:
  runs: 4
  episodes: 300
  block: 20
  final_window: 50
output: {dir: results/hall}
variants:
  - {name: planner, learning: {algorithm: planner}}
  - {name: cfq-auto, learning: {algorithm: cfq}}
