# An open arena with nine pillars on the Box2D world (issue 18's open arena): 10 m x 10 m, pillars of 0.6 m
# on a 3 x 3 grid, a 0.1 m lattice, the goal in a corner; CFQ against the planner that knows the ground.
name: arena
seed: 5
world:
  bounds: [0.0, 0.0, 10.0, 10.0]
  walls:
    - {polygon: [[2.2, 2.2], [2.8, 2.2], [2.8, 2.8], [2.2, 2.8]]}
    - {polygon: [[4.7, 2.2], [5.3, 2.2], [5.3, 2.8], [4.7, 2.8]]}
    - {polygon: [[7.2, 2.2], [7.8, 2.2], [7.8, 2.8], [7.2, 2.8]]}
    - {polygon: [[2.2, 4.7], [2.8, 4.7], [2.8, 5.3], [2.2, 5.3]]}
    - {polygon: [[4.7, 4.7], [5.3, 4.7], [5.3, 5.3], [4.7, 5.3]]}
    - {polygon: [[7.2, 4.7], [7.8, 4.7], [7.8, 5.3], [7.2, 5.3]]}
    - {polygon: [[2.2, 7.2], [2.8, 7.2], [2.8, 7.8], [2.2, 7.8]]}
    - {polygon: [[4.7, 7.2], [5.3, 7.2], [5.3, 7.8], [4.7, 7.8]]}
    - {polygon: [[7.2, 7.2], [7.8, 7.2], [7.8, 7.8], [7.2, 7.8]]}
goal: {rect: [8.8, 8.8, 10.0, 10.0]}
start: {random: free}
physics: {backend: box2d}
discretisation: {lattice: square8, cells: [100, 100]}
macro_states: {auto: {}}
experiment: {runs: 4, episodes: 300, block: 20, max_steps: 5000, final_window: 50}
output: {dir: results/floors/box2d/arena}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: planner, learning: {algorithm: planner}}
  - {name: planner-ground, learning: {algorithm: planner-ground}}
