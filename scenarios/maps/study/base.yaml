# The maps study (docs/maps.md): each map on the paper's discrete grid world with the paper's parameters and
# ONE set of cfq's defaults for all maps (n_min 17, macro_states.auto target 24), 20 runs of 10,000 episodes,
# against the exact optimum. Each study file includes its map, then this file: [../MAP.yaml, base.yaml].
physics: {backend: grid, slip: 0.0}
reward: {time_cost: 1.0, collision_cost: 0.0, goal_reward: 0.0}
learning:
  gamma: 0.99
  alpha: {initial: 0.3, decay: 0.9999}
  epsilon: {initial: 0.2, decay: 0.99975}
experiment:
  runs: 20
  episodes: 10000
  block: 50
  max_steps: 20000
  final_window: 500
  reference: {optimal: true}
variants:
  - {name: cfq-auto, learning: {algorithm: cfq}}
  - {name: coarse-q-auto, learning: {algorithm: coarse-q}}
  - {name: cfq-uniform-16, macro_states: {auto: null, uniform: [4, 4]}, learning: {algorithm: cfq}}
macro_states: {uniform: null, auto: {target: 24}}
