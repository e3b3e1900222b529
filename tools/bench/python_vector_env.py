#!/usr/bin/env python3
"""Box2D decisions per second from Python (cfq.make_vec_env with 1, 2 and 8 environments on 2 threads,
random actions drawn beforehand) against the C++ runner's own rate on the same scenario (Q-learning on S, the
cheapest learner, on 2 threads). Medians of REPEATS measurements, ratios within one run of this script:

    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_vector_env.py [--repeats 5] [--seconds 3]
"""

import argparse
import pathlib
import statistics
import time

import numpy as np

import cfq

SIZES = (1, 2, 8, 32)
HOUSE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "house" / "base.yaml"


def vector_rate(num_envs, seconds, threads, copy=True):
    vec = cfq.make_vec_env(HOUSE, num_envs, threads=threads, copy=copy)
    vec.reset(seed=0)
    actions = np.random.default_rng(0).integers(0, 8, size=(4096, num_envs))
    steps = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for row in actions[:256]:
            vec.step(row)
        steps += 256
        actions = np.roll(actions, 256, axis=0)
    return steps * num_envs / (time.perf_counter() - start)


def runner_rate(threads):
    result = cfq.run(HOUSE, runs=2, episodes=60, threads=threads, overrides={"learning.algorithm": "q"})
    decisions = sum(s["decisions"] for s in result["summary"].values())
    return decisions / result["wall_seconds"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    rates = {"runner": []}
    for _ in range(args.repeats):  # interleaved, so that the machine's noise falls on all alike
        rates["runner"].append(runner_rate(args.threads))
        for n in SIZES:
            rates.setdefault(n, []).append(vector_rate(n, args.seconds, args.threads))
        rates.setdefault("8 copy=False", []).append(vector_rate(8, args.seconds, args.threads, copy=False))
    runner = statistics.median(rates["runner"])
    print(f"C++ runner (q, {args.threads} threads): {runner:12,.0f} decisions/s")
    for n in SIZES:
        median = statistics.median(rates[n])
        print(f"make_vec_env({n}), {args.threads} threads: {median:12,.0f} decisions/s  = {median / runner:.2f} x runner")
    median = statistics.median(rates["8 copy=False"])
    print(f"make_vec_env(8, copy=False), {args.threads} threads: {median:12,.0f} decisions/s  = {median / runner:.2f} x runner")


if __name__ == "__main__":
    main()
