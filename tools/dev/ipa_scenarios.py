#!/usr/bin/env python3
"""The room-segmentation benchmark's floors as cfq scenarios (docs/maps.md, "Real floors").

    /usr/bin/python3 tools/dev/ipa_scenarios.py convert TEST_MAPS DIR   # the benchmark's images -> ROS maps
    /usr/bin/python3 tools/dev/ipa_scenarios.py scenarios DIR OUT       # a scenario per map in OUT

TEST_MAPS is the folder ipa_room_segmentation/common/files/test_maps of ipa320/ipa_coverage_planning (fetch it
yourself; nothing of it is in this repository). `convert` writes, for every NAME.png that has a
NAME_gt_segmentation.png, NAME.png as one 8-bit grey image in the benchmark's convention (grey >= 250 free as
254, 205 unknown, every other shade occupied, as ../shared/maps/ipa/NOTICE.md describes), NAME-rooms.png (the
ground truth, unchanged) and NAME-map.yaml (ROS map_server: 0.05 m per pixel, trinary). `scenarios` writes
OUT/NAME.yaml: the grid world on a 0.2 m lattice, derived macro-states, the goal a 1.2 m square at the free cell
with 0.8 m of clearance that lies farthest along the floor from the floor's centre, CFQ, Coarse Q and Q-learning.
Needs numpy and PIL (Debian's python3-numpy and python3-pil).
"""
import collections
import os
import shutil
import sys

import numpy as np
from PIL import Image

RES = 0.05


def convert(src, dst):
    os.makedirs(dst, exist_ok=True)
    for f in sorted(os.listdir(src)):
        if not f.endswith("_gt_segmentation.png"):
            continue
        name = f[: -len("_gt_segmentation.png")]
        grey = np.asarray(Image.open(os.path.join(src, name + ".png")).convert("L")).astype(int)
        out = np.zeros(grey.shape, np.uint8)
        out[grey >= 250] = 254
        out[grey == 205] = 205
        Image.fromarray(out).save(os.path.join(dst, name + ".png"))
        shutil.copy(os.path.join(src, f), os.path.join(dst, name + "-rooms.png"))
        with open(os.path.join(dst, name + "-map.yaml"), "w") as y:
            y.write(f"image: {name}.png\nmode: trinary\nresolution: {RES}\norigin: [0.0, 0.0, 0.0]\n"
                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
        print(name)


MOVES = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)]


def goal_of(img, cell):
    """The goal's centre: the free cell with 4 cells of clearance farthest (in moves) from the floor's centre."""
    k = int(round(cell / RES))
    h, w = img.shape
    cols, rows = w // k, h // k
    free = np.zeros((rows, cols), bool)
    for r in range(rows):
        block = img[h - (r + 1) * k: h - r * k, : cols * k].reshape(k, cols, k)
        free[r] = (block == 254).all(axis=(0, 2))

    def neighbours(r, c):
        for dc, dr in MOVES:
            rr, cc = r + dr, c + dc
            if 0 <= rr < rows and 0 <= cc < cols and free[rr, cc]:
                if dc and dr and not (free[r, cc] and free[rr, c]):
                    continue
                yield rr, cc

    label = -np.ones(free.shape, int)
    sizes = []
    for r in range(rows):
        for c in range(cols):
            if free[r, c] and label[r, c] < 0:
                stack, n = [(r, c)], 0
                label[r, c] = len(sizes)
                while stack:
                    a, b = stack.pop()
                    n += 1
                    for p in neighbours(a, b):
                        if label[p] < 0:
                            label[p] = len(sizes)
                            stack.append(p)
                sizes.append(n)
    floor = label == int(np.argmax(sizes))
    clear = np.full(free.shape, 10 ** 6)
    queue = collections.deque()
    for r in range(rows):
        for c in range(cols):
            if not floor[r, c]:
                clear[r, c] = 0
                queue.append((r, c))
    while queue:
        a, b = queue.popleft()
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                rr, cc = a + dr, b + dc
                if 0 <= rr < rows and 0 <= cc < cols and clear[rr, cc] > clear[a, b] + 1:
                    clear[rr, cc] = clear[a, b] + 1
                    queue.append((rr, cc))
    ys, xs = np.nonzero(floor)
    cy, cx = ys.mean(), xs.mean()
    # The first such cell in reading order (bottom row first), and below the first in breadth-first order.
    centre = min(zip(ys, xs), key=lambda p: (p[0] - cy) ** 2 + (p[1] - cx) ** 2)
    dist = {centre: 0}
    queue = collections.deque([centre])
    while queue:
        p = queue.popleft()
        for q in neighbours(*p):
            if floor[q] and q not in dist:
                dist[q] = dist[p] + 1
                queue.append(q)
    goal = max((p for p in dist if clear[p] >= 4), key=lambda p: dist[p])
    return (goal[1] + 0.5) * cell, (goal[0] + 0.5) * cell


def scenarios(src, out, cell=0.2):
    os.makedirs(out, exist_ok=True)
    for f in sorted(os.listdir(src)):
        if not f.endswith("-map.yaml"):
            continue
        name = f[: -len("-map.yaml")]
        img = np.asarray(Image.open(os.path.join(src, name + ".png")))
        h, w = img.shape
        gx, gy = goal_of(img, cell)
        with open(os.path.join(out, name + ".yaml"), "w") as y:
            y.write(f"""# {name} of the room-segmentation benchmark (Bormann et al., ICRA 2016), written by tools/dev/ipa_scenarios.py
name: ipa-{name}
seed: 3
world:
  map: {os.path.abspath(os.path.join(src, f))}
goal:
  rect: [{gx - 0.6:.2f}, {gy - 0.6:.2f}, {gx + 0.6:.2f}, {gy + 0.6:.2f}]
start: {{random: free}}
physics: {{backend: grid}}
discretisation: {{lattice: square8, cells: [{round(w * RES / cell)}, {round(h * RES / cell)}]}}
macro_states: {{auto: {{}}}}
experiment: {{runs: 2, episodes: 3000, block: 50, max_steps: 50000, final_window: 500, reference: {{optimal: true}}}}
output: {{dir: results/floors/ipa/{name}}}
variants:
  - {{name: cfq, learning: {{algorithm: cfq}}}}
  - {{name: coarse-q, learning: {{algorithm: coarse-q}}}}
  - {{name: q, learning: {{algorithm: q}}}}
""")
        print(name, round(gx, 2), round(gy, 2))


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "convert":
        convert(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "scenarios":
        scenarios(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
