#!/usr/bin/env python3
"""A small DQN (PyTorch, Debian's python3-torch; optional, never needed by the tests) on "position"
observations of the Box2D house, against CFQ-16 at equal environment steps (S-level decisions). Writes the
curves of both against the decisions spent and prints the final table (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 tools/examples/dqn_house.py [--steps 100000] [--out results/dqn]
"""

import argparse
import pathlib
import time

import numpy as np

import cfq

ROOT = pathlib.Path(__file__).resolve().parents[2]
HOUSE = ROOT / "scenarios" / "house.yaml"
CAP = 2000  # decisions per episode, for both learners


def run_dqn(total_steps, seed):
    import torch
    from torch import nn

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    env = cfq.make_env(HOUSE, variant="cfq-16", overrides={"experiment.max_steps": CAP})
    low, high = env.observation_space.low[:2], env.observation_space.high[:2]

    def features(obs):  # positions scaled to [-1, 1], velocities as they are (about +-1 m/s)
        return np.concatenate([2 * (obs[:2] - low) / (high - low) - 1, obs[2:]]).astype(np.float32)

    actions = int(env.action_space.n)
    net = nn.Sequential(nn.Linear(4, 128), nn.ReLU(), nn.Linear(128, 128), nn.ReLU(), nn.Linear(128, actions))
    target = nn.Sequential(nn.Linear(4, 128), nn.ReLU(), nn.Linear(128, 128), nn.ReLU(), nn.Linear(128, actions))
    target.load_state_dict(net.state_dict())
    optimiser = torch.optim.Adam(net.parameters(), lr=5e-4)
    size = min(total_steps, 100_000)
    buffer = {"s": np.zeros((size, 4), np.float32), "a": np.zeros(size, np.int64), "r": np.zeros(size, np.float32),
              "s2": np.zeros((size, 4), np.float32), "g": np.zeros(size, np.float32)}
    filled, steps, episode = 0, 0, 0
    curve = []  # (decisions so far, episode time to goal or cap in seconds, reached goal)
    while steps < total_steps:
        obs, info = env.reset(seed=int(rng.integers(2**31)))
        x = features(obs)
        done = False
        while not done and steps < total_steps:
            epsilon = max(0.05, 1.0 - steps / (0.5 * total_steps))
            if rng.random() < epsilon:
                action = int(rng.integers(actions))
            else:
                with torch.no_grad():
                    action = int(net(torch.from_numpy(x)).argmax())
            obs, reward, terminated, truncated, info = env.step(action)
            x2 = features(obs)
            k = filled % size
            # Eq. 4's discount for the interval; none after the goal (a truncation bootstraps).
            buffer["s"][k], buffer["a"][k], buffer["r"][k], buffer["s2"][k] = x, action, reward, x2
            buffer["g"][k] = 0.0 if terminated else info["discount"]
            filled += 1
            steps += 1
            x = x2
            done = terminated or truncated
            if filled >= 1000 and steps % 2 == 0:
                idx = rng.integers(min(filled, size), size=128)
                s, a, r = (torch.from_numpy(buffer[key][idx]) for key in ("s", "a", "r"))
                s2, g = torch.from_numpy(buffer["s2"][idx]), torch.from_numpy(buffer["g"][idx])
                with torch.no_grad():
                    best = net(s2).argmax(dim=1, keepdim=True)  # double DQN
                    y = r + g * target(s2).gather(1, best).squeeze(1)
                q = net(s).gather(1, a.unsqueeze(1)).squeeze(1)
                loss = nn.functional.smooth_l1_loss(q, y)
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
            if steps % 2000 == 0:
                target.load_state_dict(net.state_dict())
        curve.append((steps, info["time"], terminated))
        episode += 1
    return np.array(curve, dtype=float)


def run_cfq(total_steps, runs, out):
    """CFQ-16 on the same house and cap, with enough episodes that every run spends total_steps decisions;
    per run, (decisions so far, block mean time) at each block's end."""
    result = cfq.run(HOUSE, runs=runs, episodes=1500, overrides={"experiment.max_steps": CAP, "experiment.block": 10,
                                                               "experiment.final_window": 50, "output.plots": False},
                     out=out)
    curves = result["curves"]["cfq-16"]
    block = np.diff(np.concatenate([[0], curves["block_end_episode"]]))
    decisions = np.cumsum(curves["steps"] * block, axis=1)
    return decisions, curves["time_s"]


def window(decisions, values, start, end):
    inside = (decisions > start) & (decisions <= end)
    return values[inside]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--cfq-runs", type=int, default=5)
    parser.add_argument("--out", default=str(ROOT / "results" / "dqn"))
    parser.add_argument("--figure", default=str(ROOT / "docs" / "figures" / "python-dqn.png"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    dqn = [run_dqn(args.steps, seed) for seed in range(args.seeds)]
    dqn_seconds = time.perf_counter() - started
    started = time.perf_counter()
    cfq_decisions, cfq_time = run_cfq(args.steps, args.cfq_runs, out / "cfq")
    cfq_seconds = time.perf_counter() - started
    last = (0.9 * args.steps, args.steps)
    print(f"equal budget: {args.steps} decisions; the last 10% ({last[0]:.0f}-{last[1]:.0f}) compared")
    finals = []
    for seed, curve in enumerate(dqn):
        part = curve[(curve[:, 0] > last[0]) & (curve[:, 0] <= last[1])]
        finals.append(part[:, 1].mean())
        print(f"  DQN seed {seed}: {len(curve)} episodes, last 10%: {len(part)} episodes, time {part[:, 1].mean():.1f} s, "
              f"goal reached {100 * part[:, 2].mean():.0f}%")
    print(f"DQN ({args.seeds} seeds, {dqn_seconds:.0f} s wall): time to goal {np.mean(finals):.1f} s")
    runs = [window(cfq_decisions[r], cfq_time[r], *last).mean() for r in range(len(cfq_decisions))]
    print(f"CFQ-16 ({args.cfq_runs} runs, {cfq_seconds:.0f} s wall): time to goal {np.mean(runs):.1f} +- "
          f"{np.std(runs, ddof=1) / np.sqrt(len(runs)):.1f} s")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for seed, curve in enumerate(dqn):
        k = 10
        smooth = np.convolve(curve[:, 1], np.ones(k) / k, mode="valid")
        ax.plot(curve[k - 1:, 0], smooth, color="tab:red", alpha=0.8, label="DQN (10-episode mean)" if seed == 0 else None)
    for r in range(len(cfq_decisions)):
        ax.plot(cfq_decisions[r], cfq_time[r], color="tab:blue", alpha=0.6, label="CFQ-16 (10-episode blocks)" if r == 0 else None)
    ax.set_xlim(0, args.steps)
    ax.set_yscale("log")
    ax.set_xlabel("environment steps (S-level decisions)")
    ax.set_ylabel("time to goal per episode (s; capped at 2000 decisions)")
    ax.set_title("Box2D house: DQN on positions vs CFQ-16, equal environment steps")
    ax.legend()
    fig.tight_layout()
    pathlib.Path(args.figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.figure, dpi=110)
    print("figure:", args.figure)


if __name__ == "__main__":
    main()
