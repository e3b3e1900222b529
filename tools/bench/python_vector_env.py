#!/usr/bin/env python3
"""Box2D decisions per second from Python (cfq.make_vec_env, random actions drawn in blocks of 4,096 steps,
never repeated) against the C++
runner's own rate on the same scenario, both on one thread: Q-learning on S (the cheapest learner) and the same
with epsilon 1 (random actions, as the Python side takes them; a random walk turns back more often, and a decision
lasts until the robot leaves its cell, so it costs more physics). Then make_vec_env(8) at threads 0, 1 and 2
with --load busy processes beside it (the wait policy is the OpenMP runtime's: OMP_WAIT_POLICY in the
environment). Medians of REPEATS measurements interleaved, ratios within one run of this script:

    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_vector_env.py [--repeats 5] [--seconds 3]
        [--load 0 1 2]
"""

import argparse
import multiprocessing
import pathlib
import statistics
import time

import numpy as np

import cfq

SIZES = (1, 2, 8, 32)
HOUSE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "house" / "base.yaml"
RANDOM = {"learning.algorithm": "q", "learning.epsilon.initial": "1", "learning.epsilon.decay": "1"}


def vector_rate(num_envs, seconds, threads=None, copy=True):
    vec = cfq.make_vec_env(HOUSE, num_envs, threads=threads, copy=copy)
    vec.reset(seed=0)
    # Never repeated within a measurement: a short table cycled over is a walk with a drift, which presses the
    # robots into walls, where a decision (until the robot leaves its cell) lasts many more physics steps.
    rng = np.random.default_rng(0)
    steps = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for row in rng.integers(0, 8, size=(4096, num_envs)):
            vec.step(row)
        steps += 4096
    return steps * num_envs / (time.perf_counter() - start)


def runner_rate(overrides):
    result = cfq.run(HOUSE, runs=2, episodes=60, threads=1, overrides=overrides)
    decisions = sum(s["decisions"] for s in result["summary"].values())
    return decisions / result["wall_seconds"]


def busy():
    while True:
        pass


def measure_sizes(repeats, seconds):
    rates = {}
    for _ in range(repeats):  # interleaved, so that the machine's noise falls on all alike
        rates.setdefault("runner", []).append(runner_rate({"learning.algorithm": "q"}))
        rates.setdefault("runner, random actions", []).append(runner_rate(RANDOM))
        for n in SIZES:
            rates.setdefault(f"make_vec_env({n})", []).append(vector_rate(n, seconds))
        rates.setdefault("make_vec_env(8, copy=False)", []).append(vector_rate(8, seconds, copy=False))
    base = statistics.median(rates["runner, random actions"])
    print(f"one thread, {repeats} interleaved repetitions; ratios to the runner with random actions: of the medians,"
          " and the median and range of each repetition's own ratio (its measurement over the runner's beside it)")
    for name, values in rates.items():
        median = statistics.median(values)
        paired = [v / r for v, r in zip(values, rates["runner, random actions"])]
        print(f"  {name:32s} {median:12,.0f} decisions/s  {median / base:5.2f} x   per repetition "
              f"{statistics.median(paired):.2f} ({min(paired):.2f}-{max(paired):.2f})")


def measure_threads(repeats, seconds, loads):
    for load in loads:
        workers = [multiprocessing.Process(target=busy, daemon=True) for _ in range(load)]
        for w in workers:
            w.start()
        try:
            rates = {}
            for _ in range(repeats):
                for threads in (0, 1, 2):
                    rates.setdefault(threads, []).append(vector_rate(8, seconds, threads=threads))
        finally:
            for w in workers:
                w.terminate()
        row = ", ".join(f"threads={t}: {statistics.median(v):,.0f}" for t, v in rates.items())
        print(f"make_vec_env(8), {load} busy processes beside it: {row} decisions/s")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--load", type=int, nargs="*", default=[0, 1, 2], help="busy processes, one row each")
    args = parser.parse_args()
    measure_sizes(args.repeats, args.seconds)
    measure_threads(args.repeats, args.seconds, args.load)


if __name__ == "__main__":
    main()
