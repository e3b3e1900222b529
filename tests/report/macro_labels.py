#!/usr/bin/env python3
"""The macro-state figures name each macro-state as cfq check does and mark the goal (issue 34): plot.py's
mark_macro_states on the house's map from `cfq map` draws one label mN per macro-state, on a cell of that
macro-state, and the goal's outline.

    macro_labels.py CFQ SCENARIOS WORK
"""

import os
import subprocess
import sys

cfq, scenarios, work = sys.argv[1:4]
subprocess.run([cfq, "map", os.path.join(scenarios, "house.yaml"), "--variant", "cfq-16", "--out", work, "--quiet"],
               check=True, stdout=subprocess.DEVNULL)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "cfq"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import plot  # noqa: E402
import results  # noqa: E402

m = results.MapColumns(os.path.join(work, "cfq-16", "cells.csv"))
free = m.kind == 0
fig, ax = plt.subplots()
plot.mark_macro_states(ax, m, free)
labels = {t.get_text(): t.get_position() for t in ax.texts}
states = sorted(int(s) for s in np.unique(m.macro_state[free & (m.macro_state >= 0)]))
assert sorted(labels) == sorted(f"m{s}" for s in states), sorted(labels)
for name, (x, y) in labels.items():  # each label sits on a free cell of its own macro-state
    cell = np.argmin((m.x - x) ** 2 + (m.y - y) ** 2)
    assert free[cell] and f"m{m.macro_state[cell]}" == name, (name, x, y)
assert ax.collections, "no goal outline"
print(f"{len(labels)} macro-states labelled on their own cells, the goal outlined")
