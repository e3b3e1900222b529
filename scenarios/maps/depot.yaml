# Nav2's depot (scenarios/maps/depot/, Apache-2.0: see NOTICE.md there), loaded unchanged as Nav2 serves it:
# a 30.2 m x 15.35 m warehouse mapped at 0.05 m/pixel, its keepout mask as walls, and the 50 % and 75 % zones
# of its speed mask as two ground patches of lower friction. A 0.1 m lattice over the map and macro-states
# derived from it; the goal is the loading bay at the top left.
name: depot
seed: 11
world:
  map: depot/depot.yaml
  keepout: depot/depot_keepout.yaml
  # The image is 15.35 m tall: the bounds round it up to a whole number of 0.1 m cells; the strip beyond the
  # image is unknown space, a wall (world.unknown: wall).
  bounds: [0.0, 0.0, 30.2, 15.4]
  ground:
    friction: 0.8
    patches:
      # Nav2's speed filter: limit = 100 - value percent. Value 50 is the 50 % zone, 25 the 75 % zone.
      - {name: slow-50, friction: 0.2, mask: {map: depot/depot_speed.yaml, values: [40, 60]}}
      - {name: slow-75, friction: 0.4, mask: {map: depot/depot_speed.yaml, values: [15, 35]}}
goal:
  rect: [0.6, 13.4, 2.0, 14.8]
start:
  random: free
robot: {radius: 0.15, mass: 5.0, speed: 1.0}
physics:
  backend: box2d
discretisation:
  lattice: square8
  cells: [302, 154]
macro_states:
  auto: {target: 24}
experiment:
  runs: 4
  episodes: 300
  block: 20
  final_window: 50
  max_steps: 20000
output: {dir: results/depot}
variants:
  - {name: planner, learning: {algorithm: planner}}
  - {name: cfq-auto, learning: {algorithm: cfq}}
