# The paper's experiment (Section 5) on its discrete grid world: the house, 100 x 100 square8 cells, reward -1 per
# step, gamma 0.99, alpha 0.3 decaying 0.9999 per episode, epsilon 0.2 decaying 0.99975, 200 runs of 10,000 episodes
# in blocks of 50, n_min 17; the references are the exact optimum (value iteration) and the paper's "Best
# Q-learning" (90,000 episodes of Q-learning, then 10,000 greedy episodes, per run). fig9, fig10 and fig11 include
# this file; their Best-Q runs are shared through output.cache.
name: paper
seed: 2009
include: ../house/base.yaml
physics: {backend: grid, slip: 0.0}
reward: {time_cost: 1.0, collision_cost: 0.0, goal_reward: 0.0}
learning:
  gamma: 0.99
  alpha: {initial: 0.3, decay: 0.9999}
  epsilon: {initial: 0.2, decay: 0.99975}
  flow: {n_min: 17, source: exact}
  # Table 1 as written, on either world: no experience replay, no macro model and no entry memory (R13, R14
  # and R12, docs/algorithms.md).
  cfq: {planning: replay, replay: 0, repeat_entry: allow}
experiment:
  runs: 200
  episodes: 10000
  block: 50
  max_steps: 20000
  final_window: 500
  reference: {optimal: true, best_q: {episodes: 90000, eval_episodes: 10000}}
output: {plots: true, cache: results/paper/cache}
