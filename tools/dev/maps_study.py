#!/usr/bin/env python3
"""The five-maps study of docs/maps.md ("How well: five maps, one set of parameters"), run and written into the
doc: its table and the sentences that quote it, between the markers <!-- maps-study:begin --> and
<!-- maps-study:end -->, so that the doc's figures are what the command gives now (issue 34).

    /usr/bin/python3 tools/dev/maps_study.py [--cfq build/cfq] [--out results/maps] [--reuse]

--reuse reads the outputs already in OUT/MAP instead of running them again.
"""

import json
import os
import pathlib
import re
import subprocess
import sys

MAPS = ["house", "house-offset", "office", "hall", "depot"]
ROOT = pathlib.Path(__file__).resolve().parents[2]
BEGIN, END = "<!-- maps-study:begin -->", "<!-- maps-study:end -->"


def option(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def variants_of(out):
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return {v["name"]: v for v in json.load(f)["variants"]}


def mean(v, key="mean_steps"):
    return f"{v['final'][key]:,.1f} +- {v['final'][key + '_stderr']:,.1f}"


def section(results):
    rows, collisions, ratios = [], [], {}
    for name, v in results:
        cfq, coarse, uniform = v["cfq-auto"], v["coarse-q-auto"], v["cfq-uniform-16"]
        optimum = cfq["reference"]["optimal_mean_steps"]
        ratio = cfq["final"]["mean_steps"] / optimum
        uniform_ratio = uniform["final"]["mean_steps"] / optimum
        ratios[name] = (ratio, uniform_ratio)
        rows.append(f"| {name} ({cfq['states']:,}, {cfq['free_states']:,}) | {optimum:.1f} | {mean(cfq)} "
                    f"({cfq['macro_states']} M) | **{ratio:.2f}** | {mean(coarse)} | {mean(uniform)} | "
                    f"{uniform_ratio:.2f} |")
        collisions.append((cfq["final"]["collisions"], coarse["final"]["collisions"]))
    worst = max(r for r, _ in ratios.values())
    cfq_collisions = max(c for c, _ in collisions)
    coarse = ", ".join(f"{c:.1f}" for _, c in collisions)
    uniform = "; ".join(f"{name} {u:.2f} x" for name, (_, u) in ratios.items())
    return "\n".join([
        BEGIN,
        "| map (cells, free) | optimum | CFQ, auto | ratio | Coarse Q, auto | CFQ, uniform 4 x 4 | ratio |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
        *rows,
        "",
        f"CFQ with derived macro-states is within {worst:.2f} x the optimum on every map, with at most "
        f"**{cfq_collisions:.2f} collisions per episode** (Coarse Q on the same partitions: {coarse}, in the order "
        f"of the table). Uniform 4 x 4 blocks: {uniform}; they serve where the map is open or its walls follow the "
        "block lines and fail where they cut across a corridor and its rooms. Written by "
        "`tools/dev/maps_study.py`, which runs the five files and rewrites this table.",
        "",
        "Learning speed, CFQ auto (mean steps in the block ending at episode 500 / 1,000 / 2,000 / 5,000): "
        + ", ".join(f"{name} " + " / ".join(f"{p['mean_steps']:,.0f}" for p in v["cfq-auto"]["curve"]
                                            if p["block_end_episode"] in (500, 1000, 2000, 5000))
                    for name, v in results) + ".",
        END])


def main():
    cfq = option("--cfq", str(ROOT / "build" / "cfq"))
    out = option("--out", str(ROOT / "results" / "maps"))
    results = []
    for name in MAPS:
        folder = os.path.join(out, name)
        if "--reuse" not in sys.argv:
            subprocess.run([cfq, "run", str(ROOT / "scenarios" / "maps" / "study" / f"{name}.yaml"), "--force",
                            "--no-plots", "--quiet", "--out", folder], check=True, stdout=subprocess.DEVNULL)
        results.append((name, variants_of(folder)))
    doc = ROOT / "docs" / "maps.md"
    text = doc.read_text(encoding="utf-8")
    if BEGIN not in text or END not in text:
        sys.exit(f"{doc}: no {BEGIN} ... {END} block to rewrite")
    text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: section(results), text, flags=re.S)
    doc.write_text(text, encoding="utf-8")
    print(f"rewrote the maps study in {doc}")


if __name__ == "__main__":
    main()
