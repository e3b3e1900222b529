# A straight 20 m hall for looking at traction: the robot starts at rest on the left and a constant east command
# (cfq simulate --policy constant:0) shows how fast it gets up to speed. Compare the floor with oil:
#   cfq simulate scenarios/physics/hall.yaml --policy constant:0 --trace floor.csv
#   cfq simulate scenarios/physics/hall.yaml --policy constant:0 --trace oil.csv --set world.ground.friction=0.05
name: hall
world:
  bounds: [0.0, 0.0, 20.0, 2.0]
  ground: {friction: 0.8}
goal: {rect: [19.0, 0.0, 20.0, 2.0]}
start: {points: [[0.55, 1.05]]}
physics: {backend: box2d, dt: 0.005}
discretisation:
  cells: [200, 20]
  hold: fixed
  interval: 0.05
macro_states: {uniform: [1, 1]}
experiment: {max_steps: 2000}
