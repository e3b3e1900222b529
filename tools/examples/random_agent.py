#!/usr/bin/env python3
"""A random agent on the Box2D house through the Gymnasium API: the mean return and steps of a few episodes.

    PYTHONPATH=build/python /usr/bin/python3 tools/examples/random_agent.py
"""

import pathlib

import numpy as np

import cfq

HOUSE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "house" / "base.yaml"


def main(episodes=5):
    env = cfq.make_env(HOUSE, overrides={"experiment.max_steps": 2000})
    env.action_space.seed(0)
    returns, lengths = [], []
    for episode in range(episodes):
        obs, info = env.reset(seed=episode)
        total, steps, done = 0.0, 0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += reward
            steps += 1
            done = terminated or truncated
        returns.append(total)
        lengths.append(steps)
    print(f"random agent, {episodes} episodes: return {np.mean(returns):.1f}, steps {np.mean(lengths):.0f}")


if __name__ == "__main__":
    main()
