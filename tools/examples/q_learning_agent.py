#!/usr/bin/env python3
"""Tabular Q-learning written in Python on "cell" observations, run by cfq's runner beside cfq's own
Q-learning on the same scenario, runs and seeds (the same continuous-time update, Eq. 4, and the same
schedules): the two should agree in distribution, not bit for bit (each draws its own random numbers).

    PYTHONPATH=build/python /usr/bin/python3 tools/examples/q_learning_agent.py [--runs 10] [--episodes 400]
"""

import argparse
import pathlib

import numpy as np

import cfq


class TabularQ(cfq.Agent):
    observation = "cell"

    def __init__(self, spec, rng):
        super().__init__(spec, rng)
        self.q = np.zeros((spec["states"], spec["actions"]))
        self.alpha0, self.alpha_decay = spec["alpha"]
        self.epsilon0, self.epsilon_decay = spec["epsilon"]
        self.alpha = self.epsilon = 0.0

    def start_episode(self, observation, info, learning, episode):
        self.alpha = self.alpha0 * self.alpha_decay ** episode if learning else 0.0
        self.epsilon = self.epsilon0 * self.epsilon_decay ** episode if learning else 0.0

    def act(self, cell, info):
        if self.epsilon > 0.0 and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.q.shape[1]))
        row = self.q[cell]
        best = np.flatnonzero(row == row.max())  # ties at random, as cfq's greedy_action
        return int(best[self.rng.integers(len(best))])

    def learn(self, cell, action, reward, next_cell, terminated, truncated, info):
        # Eq. 4: no bootstrap after the goal; after a truncation, yes (a time limit does not end the task).
        bootstrap = 0.0 if terminated else info["discount"] * self.q[next_cell].max()
        self.q[cell, action] += self.alpha * (reward + bootstrap - self.q[cell, action])


SCENARIO = """name: small-house
world:
  ascii:
    cell: 1.0
    rows: |
      ############
      #......#..G#
      #......#...#
      #..........#
      #......#...#
      ####.###...#
      #..........#
      #......#...#
      ############
physics: {backend: grid}
discretisation: {cells: [12, 9]}
macro_states: {uniform: [1, 1]}
learning: {alpha: {initial: 0.3, decay: 0.999}, epsilon: {initial: 0.2, decay: 0.995}}
experiment: {block: 20, final_window: 100, reference: {optimal: true}}
variants:
  - {name: cfq-q, learning: {algorithm: q}}
  - {name: python-q, learning: {algorithm: python}}
"""


def compare(folder, runs, episodes, threads=2):
    path = pathlib.Path(folder) / "small-house.yaml"
    path.write_text(SCENARIO)
    return cfq.run(path, runs=runs, episodes=episodes, threads=threads, agent=TabularQ)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--episodes", type=int, default=400)
    args = parser.parse_args()
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        result = compare(folder, args.runs, args.episodes)
    for variant, s in result["summary"].items():
        print(f"{variant:10s} final steps {s['steps']:7.2f} +- {s['steps_stderr']:.2f}   optimum {s['optimal_steps']:.2f}"
              f"   {s['decisions'] / s['thread_seconds']:,.0f} decisions/s")


if __name__ == "__main__":
    main()
