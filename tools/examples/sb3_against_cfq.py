#!/usr/bin/env python3
"""Stable-Baselines3's PPO and DQN (SB3's defaults and one tuned setting each) against cfq's CFQ, Q-learning and
Coarse Q on the house, at equal environment steps (S-level decisions), on the grid world or on Box2D. Writes each
learner's episodes (the environment steps spent when it ended, its length, time to the goal, reached or not) to
OUT/episodes.csv, the curves to OUT/curves.png, and prints the table of docs/python.md.

Needs Stable-Baselines3 and torch (Debian's python3-torch; SB3 from ../shared/ext, see its README); never run by
the tests, which train for a few thousand steps only (tests/python/test_real_sb3.py).

    PYTHONPATH=build/python:build/ext/gymnasium-src:build/ext/sb3-src /usr/bin/python3 \\
        tools/examples/sb3_against_cfq.py --backend grid --steps 200000 --seeds 2 --out results/sb3-grid
"""

import argparse
import csv
import os
import pathlib
import time

import numpy as np

import cfq

ROOT = pathlib.Path(__file__).resolve().parents[2]
HOUSE = ROOT / "scenarios" / "house.yaml"
CFQ_LEARNERS = {"cfq-16": "CFQ-16", "q-100x100": "Q-learning on S", "coarse-q-16": "Coarse Q-16"}


def sb3_settings():
    """name -> (algorithm, environments, normalise observations, keyword arguments). The tuned settings: observations
    scaled by VecNormalize, a longer horizon (gamma 0.999: an episode of the house lasts hundreds of decisions),
    a wider network, and for DQN a longer exploration and a larger replay."""
    wide = {"net_arch": [128, 128]}
    return {
        "PPO (SB3 defaults)": ("PPO", 8, False, {}),
        "PPO (tuned)": ("PPO", 8, True, {"gamma": 0.999, "n_steps": 512, "batch_size": 256, "ent_coef": 0.01,
                                         "policy_kwargs": wide}),
        "DQN (SB3 defaults)": ("DQN", 1, False, {}),
        "DQN (tuned)": ("DQN", 1, True, {"gamma": 0.999, "learning_rate": 5e-4, "buffer_size": 100_000,
                                         "learning_starts": 5_000, "batch_size": 128, "target_update_interval": 2_000,
                                         "exploration_fraction": 0.5, "exploration_final_eps": 0.05,
                                         "policy_kwargs": wide}),
    }


def overrides_for(backend):
    return {"physics.backend": backend}


def run_sb3(name, setting, backend, steps, seed, greedy):
    """One training of an SB3 setting: its episodes as (steps spent, length, time, reached), then `greedy`
    episodes of its deterministic policy."""
    import stable_baselines3 as sb3
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecNormalize

    import cfq.sb3

    algorithm, envs, normalise, kwargs = setting
    venv = cfq.sb3.make_vec_env(HOUSE, envs, variant="cfq-16", overrides=overrides_for(backend))
    venv.seed(seed)
    if normalise:
        venv = VecNormalize(venv, norm_obs=True, norm_reward=False)
    lengths = np.zeros(envs, dtype=np.int64)
    episodes = []

    class Record(BaseCallback):
        def _on_step(self):
            lengths[:] += 1
            for i in np.flatnonzero(self.locals["dones"]):
                info = self.locals["infos"][i]
                episodes.append((self.num_timesteps, int(lengths[i]), float(info["time"]),
                                 not info["TimeLimit.truncated"]))
                lengths[i] = 0
            return True

    model = getattr(sb3, algorithm)("MlpPolicy", venv, seed=seed, verbose=0, **kwargs)
    model.learn(steps, callback=Record())
    if normalise:
        venv.training = False  # the statistics as learnt, not updated by the evaluation
    evaluation = evaluate(model, venv, greedy, seed)
    venv.close()
    return episodes, evaluation


def evaluate(model, venv, count, seed):
    """`count` episodes of the model's deterministic policy on its own environments (fresh starts): their
    decisions, time and whether they reached the goal."""
    venv.seed(10_000 + seed)
    obs = venv.reset()
    lengths = np.zeros(venv.num_envs, dtype=np.int64)
    done = []
    while len(done) < count:
        actions, _ = model.predict(obs, deterministic=True)
        obs, _, dones, infos = venv.step(actions)
        lengths += 1
        for i in np.flatnonzero(dones):
            done.append((int(lengths[i]), float(infos[i]["time"]), not infos[i]["TimeLimit.truncated"]))
            lengths[i] = 0
    return done[:count]


def run_cfq_learners(backend, steps, runs, greedy):
    """cfq's learners, each for as many episodes as every run fits in `steps` decisions: their episodes per
    variant and run, and `greedy` greedy episodes after learning (the summary's evaluation)."""
    overrides = {**overrides_for(backend), "experiment.block": 1, "experiment.final_window": 1}
    probe = cfq.run(HOUSE, runs=runs, episodes=20_000 if backend == "grid" else 3_000, threads=2,
                    overrides=overrides, variants=list(CFQ_LEARNERS))
    out, evaluations = {}, {}
    for variant in CFQ_LEARNERS:
        spent = np.cumsum(probe["curves"][variant]["steps"], axis=1)
        fit = int(min(np.searchsorted(row, steps, side="right") for row in spent))  # episodes within the budget
        result = cfq.run(HOUSE, runs=runs, episodes=max(fit, 1), threads=2,
                         overrides={**overrides, "experiment.evaluation": greedy}, variants=[variant])
        curves = result["curves"][variant]
        for run in range(runs):
            spent_run = np.cumsum(curves["steps"][run])
            out[(variant, run)] = list(zip(spent_run.astype(int), curves["steps"][run].astype(int),
                                           curves["time_s"][run], curves["reached_goal"][run] > 0.5))
        evaluations[variant] = (fit, result["summary"][variant].get("evaluation"))
    return out, evaluations


def write_csv(path, rows):
    tmp = path.with_suffix(".tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["learner", "seed", "steps_spent", "length", "time", "reached"])
        w.writerows(rows)
    os.replace(tmp, path)


def plot(path, curves, steps, unit):
    """Each learner's episodes as points (where in the budget each ended, how long it took) and the running
    median over a fortieth of its seeds' episodes (at least 5) in the order they ended; the legend beside the axes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(11, 5.5), dpi=110)
    for k, (learner, per_seed) in enumerate(curves.items()):
        episodes = sorted(e for seed in per_seed for e in seed)
        if not episodes:
            continue
        colour = f"C{k}"
        spent = np.array([e[0] for e in episodes])
        length = np.array([e[2] if unit == "s" else e[1] for e in episodes], dtype=float)
        ax.scatter(spent, length, s=6, color=colour, alpha=0.35, linewidths=0)
        window = max(5, len(length) // 40)  # a fortieth of the episodes: 181 of CFQ-16's, 5 of a PPO's
        median = [np.median(length[max(0, i - window + 1):i + 1]) for i in range(len(length))]
        ax.plot(spent, median, color=colour, lw=1.8, label=f"{learner} ({len(per_seed)}, {len(episodes)} episodes)")
    ax.set_yscale("log")
    ax.set_xlim(0, steps)
    ax.set_xlabel("environment steps (S-level decisions) when the episode ended")
    ax.set_ylabel("time to the goal or the cap per episode (s)" if unit == "s" else "steps per episode")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9, title="learner (seeds or runs)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--backend", choices=["grid", "box2d"], default="grid")
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--runs", type=int, default=4, help="runs of each cfq learner")
    parser.add_argument("--greedy", type=int, default=10, help="greedy episodes of each final policy")
    parser.add_argument("--only", default=None, help="SB3 settings whose name contains this text")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("results/sb3-against-cfq"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    unit = "s" if args.backend == "box2d" else "steps"
    curves, rows, table = {}, [], []
    started = time.time()
    cfq_episodes, cfq_greedy = run_cfq_learners(args.backend, args.steps, args.runs, args.greedy)
    for (variant, run), episodes in sorted(cfq_episodes.items()):
        curves.setdefault(CFQ_LEARNERS[variant], []).append(episodes)
        rows += [(CFQ_LEARNERS[variant], run, *e) for e in episodes]
    print(f"cfq's learners: {time.time() - started:.0f} s", flush=True)
    greedy = {CFQ_LEARNERS[v]: e for v, e in cfq_greedy.items()}
    for name, setting in sb3_settings().items():
        if args.only and args.only not in name:
            continue
        for seed in range(args.seeds):
            started = time.time()
            episodes, evaluation = run_sb3(name, setting, args.backend, args.steps, seed, args.greedy)
            curves.setdefault(name, []).append(episodes)
            greedy.setdefault(name, []).append(evaluation)
            rows += [(name, seed, *e) for e in episodes]
            print(f"{name}, seed {seed}: {len(episodes)} episodes, {time.time() - started:.0f} s", flush=True)
    write_csv(args.out / "episodes.csv", rows)
    plot(args.out / "curves.png", curves, args.steps, unit)
    write_table(args.out / "table.md", curves, greedy, args.steps, args.greedy, unit)
    print((args.out / "table.md").read_text(encoding="utf-8"))


def write_table(path, curves, greedy, steps, count, unit):
    """The table of docs/python.md: per learner, the episodes that ended within the budget, the last 10 of them
    (each seed's or run's mean, averaged), and the greedy episodes of the final policy."""
    value = (lambda e: e[2]) if unit == "s" else (lambda e: e[1])
    lines = [f"{steps:,} environment steps each; the learning episodes that ended, the last 10 of them, and "
             f"{count} greedy episodes of the final policy ({unit} per episode, reached the goal)", "",
             f"| learner | seeds or runs | steps at the last end | episodes ended | last 10: {unit} per episode | "
             f"last 10: reached | greedy: {unit} per episode | greedy: reached |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for learner, per_seed in curves.items():
        ended = [episodes for episodes in per_seed if episodes]
        spent = [episodes[-1][0] for episodes in ended]
        last = np.mean([np.mean([value(e) for e in episodes[-10:]]) for episodes in ended]) if ended else np.nan
        reached = np.mean([np.mean([e[3] for e in episodes[-10:]]) for episodes in ended]) if ended else np.nan
        g = greedy.get(learner)
        if isinstance(g, tuple):  # cfq's: (episodes, the summary's evaluation block)
            e = g[1]
            g_text = f"{e['time_s' if unit == 's' else 'steps']:.1f} | {100 * e['reached_goal']:.0f} %"
        else:
            flat = [x for seed in g for x in seed]
            g_text = (f"{np.mean([x[1] if unit == 's' else x[0] for x in flat]):.1f} | "
                      f"{100 * np.mean([x[2] for x in flat]):.0f} %")
        spent_text = f"{min(spent):,}-{max(spent):,}" if spent else "-"
        lines.append(f"| {learner} | {len(per_seed)} | {spent_text} | {np.mean([len(x) for x in per_seed]):.1f} | "
                     f"{last:.1f} | {100 * reached:.0f} % | {g_text} |")
    tmp = path.with_suffix(".tmp")
    tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    os.replace(tmp, path)

if __name__ == "__main__":
    main()
