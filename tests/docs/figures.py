#!/usr/bin/env python3
"""Figures the docs quote from a command, checked against the command (issue 34): each entry runs `cfq check
--json` on a scenario and formats the sentence the doc writes with the numbers it gives now; the test fails,
naming the doc and the sentence expected, when a doc's figure drifts from what the command says.

    figures.py CFQ SOURCE_DIR
"""

import json
import pathlib
import re
import subprocess
import sys

# (doc, scenario, variant or None, template): the template's fields are check --json's keys, slow50 and slow75
# the depot's patches; whitespace is compared collapsed, so a sentence may wrap anywhere.
CHECKS = [
    ("docs/maps.md", "scenarios/maps/depot.yaml", None,
     "`cfq check scenarios/maps/depot.yaml --json` reports {states:,} cells, {free_states:,} free "
     "({cut_off_states:,} cut off: the shelf interiors, closed by their one-pixel outlines), {reachable_starts:,} "
     "that can start an episode (room for the disc), {goal_states:,} goal cells, {slow50:,} and {slow75:,} free "
     "cells on the two patches, {macro_states} macro-states, all constraints hold."),
    ("docs/algorithms.md", "scenarios/house.yaml", "cfq-16",
     "(`scenarios/house.yaml`, {cols} x {rows} square8, {free_states:,} free cells,"),
    ("docs/reproduction.md", "scenarios/house.yaml", "cfq-16",
     "(10 m x 10 m, four rooms, {free_states:,} free cells of {states:,})"),
]


def collapsed(text):
    return re.sub(r"\s+", " ", text)


def main():
    cfq, source = sys.argv[1], pathlib.Path(sys.argv[2])
    drifted = 0
    for doc, scenario, variant, template in CHECKS:
        command = [cfq, "check", str(source / scenario), "--json"] + (["--variant", variant] if variant else [])
        done = subprocess.run(command, capture_output=True, text=True, check=False)
        report = json.loads(done.stdout.splitlines()[0])
        patches = report.get("patch_states", {})
        values = {**report, "cols": report["cells"][0], "rows": report["cells"][1],
                  "slow50": patches.get("slow-50", 0), "slow75": patches.get("slow-75", 0)}
        expected = collapsed(template.format(**values))
        if expected not in collapsed((source / doc).read_text(encoding="utf-8")):
            print(f"{doc}: expected, from `cfq check {scenario} --json`: {expected}")
            drifted += 1
    if drifted:
        sys.exit(1)
    print(f"every figure of {len(CHECKS)} sentences matches its command")


if __name__ == "__main__":
    main()
