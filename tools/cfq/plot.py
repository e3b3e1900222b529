#!/usr/bin/env python3
"""Draws the figures of a cfq output directory (cfq run calls it), or of a comparison (cfq compare calls it).

    plot.py OUT [--quiet]
    plot.py --compare DIR OUT_A OUT_B ... [--quiet]     DIR/figures/compare.png: time to goal and collisions of
                                                        each variant on each ground (one output per ground),
                                                        and each ground's own figures as plot.py OUT draws them
    plot.py --curves OUT NAME=REGEX ... [--quiet]      OUT/figures/curves-NAME.png: the curves of the variants whose
                                                        name matches REGEX (one figure of a combined run each)
    plot.py --flow DIR ... [--quiet]                    DIR/flow.png from the n_tf_mean.csv and r_tf.csv of cfq flow
    plot.py --map DIR ... [--quiet]                     DIR/scenario.png and DIR/macro-states.png from the
                                                        DIR/cells.csv of cfq map

Writes OUT/figures/*.png and prints their paths:
  curves.png                   mean steps per episode against episodes, one line per variant, with a band of one
                               standard error over runs and the references dashed (the paper's Figures 9-11);
  flow-VARIANT.png             mean_a N_TF per cell (Figure 5) and the region R_TF (Figure 6);
  macro-VARIANT.png            the macro-state partition (Figure 8);
  policy-VARIANT.png           the first run's greedy policy as arrows, and its sample trajectories over the map with
                               walls, ground patches and the goal.
Needs matplotlib (Debian: python3-matplotlib). When the python3 that runs it lacks matplotlib and Debian's
/usr/bin/python3 has it, it runs itself again with that one.
"""
import csv
import json
import math
import os
import re
import shutil
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results  # noqa: E402

plt = results.pyplot("plot.py")
import matplotlib  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
import numpy as np  # noqa: E402

# Macro-state colours: cfq gives each macro-state a colour index that no neighbouring macro-state shares
# (experiment/scenario_map.hpp); the index picks from this palette (tab20's distinct light and dark tones, then
# golden-angle hues for the rare partition that needs more).
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf",
           "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5", "#c49c94", "#f7b6d2", "#dbdb8d", "#9edae5"]


def palette_colour(index):
    if index < len(PALETTE):
        return matplotlib.colors.to_rgb(PALETTE[index])
    import colorsys
    return colorsys.hsv_to_rgb(((index - len(PALETTE)) * 0.618033988749895) % 1.0, 0.55, 0.9)


# Square8, square4 and hex6 action directions in the lattice's order (counter-clockwise from east).
DIRECTIONS = {
    8: [(math.cos(k * math.pi / 4), math.sin(k * math.pi / 4)) for k in range(8)],
    4: [(math.cos(k * math.pi / 2), math.sin(k * math.pi / 2)) for k in range(4)],
    6: [(math.cos(k * math.pi / 3), math.sin(k * math.pi / 3)) for k in range(6)],
}


def read_matrix(path):
    with open(path, newline="") as f:
        return [[float(v) if v not in ("",) else math.nan for v in row] for row in csv.reader(f)]


def save(fig, path, written):
    try:
        results.make_folder(os.path.dirname(path))
        results.write_output(path, lambda tmp: fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png"))
    finally:
        plt.close(fig)
    written.append(path)


def plot_curves(out, summary, written, figure="curves", pattern=None):
    # Steps above, the share of episodes that reached the goal below: a flat line at the step cap is an
    # episode that never reached it.
    fig, (ax, goal_ax) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    references = []
    caps = set()
    for variant in summary["variants"]:
        if pattern is not None and not re.search(pattern, variant["name"]):
            continue
        curve = variant["curve"]
        if not curve:
            continue
        x = [p["block_end_episode"] for p in curve]
        y = [p["mean_steps"] for p in curve]
        e = [p["mean_steps_stderr"] for p in curve]
        label = variant["name"]
        if "algorithm" in variant:  # a live summary (a run under way) has the curves alone
            on_cells = not results.on_macro_states(variant)
            size = f'|S|={variant["states"]}' if on_cells else f'|M|={variant["macro_states"]}'
            label += f' ({variant["algorithm"]}, {size})'
        line, = ax.plot(x, y, label=label, linewidth=1.2)
        ax.fill_between(x, [a - b for a, b in zip(y, e)], [a + b for a, b in zip(y, e)], color=line.get_color(),
                        alpha=0.25, linewidth=0)
        if "reached_goal" in curve[0]:
            goal_ax.plot(x, [100.0 * p["reached_goal"] for p in curve], color=line.get_color(), linewidth=1.2)
        if "success" in curve[0]:  # reached without any contact: the navigation benchmarks' success
            goal_ax.plot(x, [100.0 * p["success"] for p in curve], color=line.get_color(), linewidth=1.0,
                         linestyle="--")
        if "max_steps" in variant:
            caps.add(variant["max_steps"])
        reference = variant.get("reference", {})
        for key, name in (("optimal_mean_steps", "optimum"), ("best_q_mean_steps", "Best Q-learning")):
            if key in reference and (name, reference[key]) not in references:
                references.append((name, reference[key]))
    for name, value in references:
        ax.axhline(value, linestyle="--", color="black" if name == "optimum" else "grey", linewidth=1.0,
                   label=f"{name} ({value:.1f})")
    for cap in sorted(caps):
        ax.axhline(cap, linestyle=":", color="red", linewidth=1.0,
                   label=f"step cap ({cap}): the goal not reached")
    goal_ax.set_xlabel("episode")
    goal_ax.set_ylabel("reached (%);\n-- with no contact")
    goal_ax.set_ylim(-5, 105)
    goal_ax.grid(True, alpha=0.3)
    ax.set_ylabel("steps per episode (mean over runs and block)")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    shown = [v for v in summary["variants"] if pattern is None or re.search(pattern, v["name"])]
    counts = sorted({v["runs"] for v in shown})
    runs = "-".join(str(c) for c in (counts[:1] + counts[-1:] if len(counts) > 1 else counts)) or "0"
    block = shown[0]["block"] if shown else 0
    so_far = " so far (the run is under way or stopped)" if summary.get("live") else ""
    ax.set_title(f"learning curves{so_far}: {runs} runs, blocks of {block} episodes, band = 1 standard error")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the curves, never over one
    save(fig, os.path.join(out, "figures", f"{figure}.png"), written)


def draw_floor(ax, m):
    """Walls black, patches tinted, the goal green."""
    layer = np.zeros(m.cols * m.rows)
    layer[m.patch >= 0] = 1.0
    layer[m.goal == 1] = 2.0
    layer[m.free == 0] = 3.0
    cmap = ListedColormap(["white", "#f3d9a4", "#8fd18f", "black"])
    ax.imshow(m.image(layer), extent=m.extent, cmap=cmap, vmin=0, vmax=3, interpolation="nearest", origin="upper")


def patch_label(m):
    """The legend's entry for the ground patches, by name."""
    present = np.unique(m.patch[m.patch >= 0])
    return "ground patch: " + ", ".join(sorted(m.patch_names[p] for p in present))


def paper_figure(scenario, number):
    """" (Figure N)" on the paper's own scenarios (fig9, fig10, fig11 and their Box2D twins), else nothing."""
    return f" (Figure {number})" if scenario.startswith("fig") else ""


def scenario_name(out):
    """The scenario's name from an output's config.yaml."""
    return results.scenario_name(out)


def plot_flow(out, name, written, scenario=""):
    draw_flow(os.path.join(out, "flow", name), name, os.path.join(out, "figures", f"flow-{name}.png"), written,
              scenario)


def draw_flow(flow_dir, name, path, written, scenario=""):
    mean_path = os.path.join(flow_dir, "n_tf_mean.csv")
    if not os.path.exists(mean_path):
        return
    mean = read_matrix(mean_path)
    region = read_matrix(os.path.join(flow_dir, "r_tf.csv"))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 5))
    gray = plt.get_cmap("gray").copy()
    gray.set_bad("#9c2a2a")  # walls, which have no N_TF
    image = a.imshow(mean, cmap=gray, interpolation="nearest")
    fig.colorbar(image, ax=a, fraction=0.046, label="mean N_TF")
    a.set_title(f"{name}: mean_a N_TF(s, a), walls red" + paper_figure(scenario, 5))
    b.imshow(region, cmap=ListedColormap(["black", "white", "#7a7a7a"]), vmin=-1, vmax=1, interpolation="nearest")
    b.set_title("R_TF in grey" + paper_figure(scenario, 6))
    for ax in (a, b):
        ax.set_xticks([])
        ax.set_yticks([])
    save(fig, path, written)


def macro_image(m, free):
    """An RGB image of the macro-states over the free cells, black elsewhere, in cfq's neighbour-distinct colours."""
    image = np.zeros((m.cols * m.rows, 3))
    shown = free & (m.colour >= 0)
    for colour in np.unique(m.colour[shown]):
        image[shown & (m.colour == colour)] = palette_colour(int(colour))
    return m.image(image)


def mark_macro_states(ax, m, shown):
    """The goal's cells outlined and each macro-state's number (cfq check's mN) on one of its own cells, the
    cell nearest its cells' mean, so that the label lies inside a macro-state of any shape (issue 34)."""
    goal = m.image((m.goal == 1).astype(float))
    if goal.any():
        ax.contour(goal, levels=[0.5], colors=["black"], linewidths=1.6, extent=m.extent, origin="upper")
        ax.contourf(goal, levels=[0.5, 1.5], colors=["none"], hatches=["////"], extent=m.extent, origin="upper")
    states = np.unique(m.macro_state[shown & (m.macro_state >= 0)])
    size = 8 if len(states) <= 40 else 6 if len(states) <= 150 else 4.5
    for state in states:
        cells = np.flatnonzero(shown & (m.macro_state == state))
        cx, cy = m.x[cells].mean(), m.y[cells].mean()
        at = cells[np.argmin((m.x[cells] - cx) ** 2 + (m.y[cells] - cy) ** 2)]
        ax.text(m.x[at], m.y[at], f"m{state}", ha="center", va="center", fontsize=size,
                bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.7, "linewidth": 0})
    ax.plot([], [], color="black", lw=1.6, label="goal (hatched)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def figure_size(extent, width=7.0):
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    return (width, max(2.5, min(12.0, width * aspect + 0.8)))


def plot_macro(out, names, m, written, scenario=""):
    """The macro-states of the variants `names`, which share this partition: drawn once, written per variant
    (the report shows each variant's own)."""
    fig, ax = plt.subplots(figsize=figure_size(m.extent, 6))
    ax.imshow(macro_image(m, m.free == 1), extent=m.extent, interpolation="nearest", origin="upper")
    mark_macro_states(ax, m, m.free == 1)
    count = len(np.unique(m.macro_state[m.macro_state >= 0]))
    ax.set_title(f"{', '.join(names)}: {count} macro-states" + paper_figure(scenario, 8), wrap=True)
    first = os.path.join(out, "figures", f"macro-{names[0]}.png")
    save(fig, first, written)
    for name in names[1:]:
        path = os.path.join(out, "figures", f"macro-{name}.png")
        results.write_output(path, lambda tmp: shutil.copyfile(first, tmp))
        written.append(path)


def plot_scenario_map(dir_, written):
    """cfq map: the scenario as cfq sees it, and its macro-states."""
    from matplotlib.patches import Patch
    m = results.MapColumns(os.path.join(dir_, "cells.csv"))
    name = os.path.basename(os.path.normpath(dir_))
    kinds = {"wall": (0.1, 0.1, 0.1), "unknown": (0.55, 0.55, 0.6), "cut_off": (0.93, 0.6, 0.6)}
    patch_colours = [(0.98, 0.85, 0.55), (0.6, 0.8, 0.95), (0.8, 0.7, 0.95), (0.95, 0.7, 0.8)]
    # The first rule that holds colours a cell: its kind, the goal, a patch, free but no start, free.
    image = np.ones((m.cols * m.rows, 3))
    image[m.start == 0] = (0.85, 0.85, 0.85)
    patches = [int(p) for p in np.unique(m.patch[m.patch >= 0])]
    for p in patches:
        image[m.patch == p] = patch_colours[p % len(patch_colours)]
    image[m.goal == 1] = (0.2, 0.7, 0.3)
    for kind, colour in kinds.items():
        image[m.kind == results.MapColumns.KINDS.index(kind)] = colour
    fig, ax = plt.subplots(figsize=figure_size(m.extent))
    ax.imshow(m.image(image), extent=m.extent, interpolation="nearest", origin="upper")
    legend = [Patch(facecolor=kinds["wall"], label="wall"), Patch(facecolor=kinds["unknown"], label="unknown space"),
              Patch(facecolor=kinds["cut_off"], label="cut off from the goal"),
              Patch(facecolor=(0.2, 0.7, 0.3), label="goal"),
              Patch(facecolor=(1, 1, 1), edgecolor="black", label="free, can start"),
              Patch(facecolor=(0.85, 0.85, 0.85), label="free, cannot start")]
    legend += [Patch(facecolor=patch_colours[p % len(patch_colours)], label=m.patch_names[p]) for p in patches]
    ax.legend(handles=legend, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    free = m.kind == 0
    ax.set_title(f"{name}: {m.cols} x {m.rows} cells, {int(free.sum())} free")
    save(fig, os.path.join(dir_, "scenario.png"), written)
    fig, ax = plt.subplots(figsize=figure_size(m.extent))
    ax.imshow(macro_image(m, free), extent=m.extent, interpolation="nearest", origin="upper")
    mark_macro_states(ax, m, free)
    count = len(np.unique(m.macro_state[(m.macro_state >= 0) & free]))
    ax.set_title(f"{name}: {count} macro-states, neighbours in distinct colours")
    save(fig, os.path.join(dir_, "macro-states.png"), written)


def plot_policy(out, name, m, written):
    extent = m.extent
    fig, ax = plt.subplots(figsize=(7, 7))
    draw_floor(ax, m)
    actions = int(m.greedy_action.max()) + 1
    directions = np.array(DIRECTIONS[8 if actions > 6 else (6 if actions > 4 else 4)], dtype=float)
    stride = max(1, m.cols // 25)
    shown = (m.greedy_action >= 0) & (m.free == 1) & (m.col % stride == 0) & (m.row % stride == 0)
    arrows = directions[m.greedy_action[shown]] if shown.any() else np.zeros((0, 2))
    ax.quiver(m.x[shown], m.y[shown], arrows[:, 0], arrows[:, 1], color="#1f4e9c", scale=45, width=0.002)
    trace = os.path.join(out, "traces", f"{name}.csv")
    truncated = 0
    if os.path.exists(trace):
        episodes, reached = {}, set()
        for r in results.csv_rows(trace):
            episodes.setdefault(r["episode"], []).append((float(r["x"]), float(r["y"])))
            if r.get("terminated") == "1":  # the trace says which episodes reached the goal
                reached.add(r["episode"])
        for episode, points in episodes.items():
            ax.plot([p[0] for p in points], [p[1] for p in points], color="#c0392b", linewidth=1.2)
            ax.plot(points[0][0], points[0][1], "o", color="#c0392b", markersize=4)
            if episode not in reached:
                truncated += 1
                ax.plot(points[-1][0], points[-1][1], "x", color="black", markersize=8, markeredgewidth=2)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    legend = [Patch(facecolor="black", label="wall"), Patch(facecolor="#8fd18f", label="goal")]
    if (m.patch >= 0).any():
        legend.append(Patch(facecolor="#f3d9a4", label=patch_label(m)))
    legend += [Line2D([], [], color="#1f4e9c", marker=r"$\rightarrow$", linestyle="", label="greedy action"),
               Line2D([], [], color="#c0392b", marker="o", label="greedy episode from its start"),
               Line2D([], [], color="black", marker="x", linestyle="",
                      label=f"truncated episode's end ({truncated})")]
    ax.legend(handles=legend, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_title(f"{name}: greedy policy of run 0 and {len(episodes) if os.path.exists(trace) else 0} greedy episodes")
    save(fig, os.path.join(out, "figures", f"policy-{name}.png"), written)


def plot_comparison(dir_, outs, written):
    grounds = []
    for out in outs:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        grounds.append((os.path.basename(os.path.normpath(out)), {v["name"]: v for v in summary["variants"]}))
    names = []
    for _, variants in grounds:
        names += [n for n in variants if n not in names]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / max(len(grounds), 1)
    for g, (ground, variants) in enumerate(grounds):
        xs = [i + (g - (len(grounds) - 1) / 2) * width for i in range(len(names))]
        # Contacts per episode (outputs before them: decisions touching a wall).
        touching = "contacts" if all("contacts" in v["final"] for v in variants.values()) else "collisions"
        for ax, key, label in ((axes[0], "mean_time_s", "time to goal (s)"),
                               (axes[1], touching, f"{touching} per episode")):
            values = [variants[n]["final"][key] if n in variants else 0.0 for n in names]
            errors = [variants[n]["final"][key + "_stderr"] if n in variants else 0.0 for n in names]
            ax.bar(xs, values, width, yerr=errors, label=ground, capsize=3)
            ax.set_ylabel(label)
    for ax in axes:
        ax.set_ylim(bottom=0)
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=30, ha="right")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend()
    axes[0].set_title("final window: mean time to goal per episode")
    axes[1].set_title("final window: contacts with walls per episode")
    save(fig, os.path.join(dir_, "figures", "compare.png"), written)


def plot_sweep(out, written):
    """figures/sweep.png: the final steps of every point against each swept key, one line per value of the
    other keys (log scale: a point whose flow takes control everywhere never reaches the goal). A key of the
    macro-states is drawn at the count each point obtained, its target in brackets."""
    path = os.path.join(out, "sweep.csv")
    if not os.path.exists(path):
        return
    rows = results.read_rows(path)
    fixed = {"variant", "runs", "macro_states", "final_steps", "final_steps_stderr", "reached_goal", "collisions",
             "collisions_stderr", "optimal_steps", "episodes_to_1_5x_optimum", "success", "contacts"}
    keys = [k for k in rows[0].keys() if k not in fixed]
    fig, axes = plt.subplots(1, len(keys), figsize=(5.5 * len(keys), 4.2), squeeze=False, sharey=True,
                             constrained_layout=True)
    for index, (ax, key) in enumerate(zip(axes[0], keys)):
        by_count = key.startswith("macro_states") and "macro_states" in rows[0]
        others = [k for k in keys if k != key]
        groups = {}
        for r in rows:
            groups.setdefault(tuple(r[k] for k in others), []).append(r)
        numeric = all(is_number(r[key]) for r in rows)
        values = list(dict.fromkeys(r[key] for r in rows))
        for i, (label, group) in enumerate(groups.items()):
            if by_count:
                xs = [int(r["macro_states"]) for r in group]
            elif numeric:
                xs = [float(r[key]) for r in group]
            else:
                xs = [values.index(r[key]) for r in group]
            order = sorted(range(len(group)), key=lambda j: xs[j])
            ys = [float(group[j]["final_steps"]) for j in order]
            errs = [float(group[j]["final_steps_stderr"]) for j in order]
            name = ", ".join(f"{k.rsplit('.', 1)[-1]}={v}" for k, v in zip(others, label)) or "final steps"
            ax.errorbar([xs[j] for j in order], ys, yerr=errs, marker="o", capsize=3, color=palette_colour(i),
                        label=name)
            if by_count:
                for j in order:
                    ax.annotate(f"({group[j][key]})", (xs[j], float(group[j]["final_steps"])),
                                textcoords="offset points", xytext=(0, 7), ha="center", fontsize=7)
        optimal = [float(r["optimal_steps"]) for r in rows if r["optimal_steps"]]
        if optimal:
            ax.axhline(optimal[0], color="black", linestyle="--", linewidth=1, label="optimum")
        if not by_count and not numeric:
            ax.set_xticks(range(len(values)))
            ax.set_xticklabels(values, rotation=30, ha="right")
        ax.set_xlabel("macro-states obtained (the target in brackets)" if by_count else key)
        if index == 0:
            ax.set_ylabel("final mean steps per episode")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
    fig.suptitle(f"sweep: {scenario_name(out)}")
    save(fig, os.path.join(out, "figures", "sweep.png"), written)


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    quiet = "--quiet" in argv
    if "--flow" in argv:
        written = []
        for dir_ in args:
            draw_flow(dir_, os.path.basename(os.path.normpath(dir_)), os.path.join(dir_, "flow.png"), written)
        for path in written:
            print("  " + path)
        return
    if "--map" in argv:
        written = []
        for dir_ in args:
            plot_scenario_map(dir_, written)
        for path in written:
            print("  " + path)
        return
    if "--curves" in argv:
        if len(args) < 2 or not all("=" in a for a in args[1:]):
            sys.exit(__doc__)
        with open(os.path.join(args[0], "summary.json")) as f:
            summary = json.load(f)
        written = []
        for spec in args[1:]:
            name, pattern = spec.split("=", 1)
            plot_curves(args[0], summary, written, "curves-" + name, pattern)
        for path in written:
            print("  " + path)
        return
    if "--compare" in argv:
        if len(args) < 2:
            sys.exit(__doc__)
        written = []
        plot_comparison(args[0], args[1:], written)
        for out in args[1:]:  # and each ground's own figures, as cfq run draws them
            draw_output(out, written)
        if not quiet:
            print("figures:")
        for path in written:
            print("  " + path)
        return
    if len(args) != 1:
        sys.exit(__doc__)
    written = []
    draw_output(args[0], written)
    if not quiet:
        print("figures:")
    for path in written:
        print("  " + path)


def draw_output(out, written, maps=None):
    """The figures of one output directory of cfq run: curves, sweep, and each variant's flow, macro-states and
    policy; of a run under way or stopped (no summary.json yet, its curves.live.csv), the curves so far."""
    live = None if os.path.isfile(os.path.join(out, "summary.json")) else results.live_summary(out)
    if live is not None:
        plot_curves(out, live, written, "curves-so-far")
        return
    summary = results.read_summary(out)
    first = len(written)
    with results.reading(out):  # curves.csv, sweep.csv, flow/: what is damaged is named, one line
        scenario = scenario_name(out)
        plot_curves(out, summary, written)
        plot_sweep(out, written)
        partitions = {}  # the variants' macro-states, drawn once per distinct partition (issue 34)
        for variant in summary["variants"]:
            name = results.file_name(variant["name"])  # as the runner names its files
            plot_flow(out, name, written, scenario)
            map_path = os.path.join(out, "maps", f"{name}.csv")
            if os.path.exists(map_path):
                m = (maps or results.Maps()).columns(map_path, variant.get("lattice_cells"))
                if results.on_macro_states(variant):  # a learner on S has no macro-states to show
                    key = (m.macro_state.shape, m.macro_state.tobytes(), m.free.tobytes())
                    partitions.setdefault(key, (m, []))[1].append(name)
                plot_policy(out, name, m, written)
        for m, names in partitions.values():
            plot_macro(out, names, m, written, scenario)
    # Written last: the figures are complete (cfq report draws them again where this file is missing).
    figures = os.path.join(out, "figures")
    text = "".join(os.path.relpath(path, figures) + "\n" for path in written[first:])

    def write_index(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
    results.make_folder(figures)
    results.write_output(os.path.join(figures, "index.txt"), write_index)


if __name__ == "__main__":
    results.run_script(main, "plot.py")
