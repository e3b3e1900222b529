#!/usr/bin/env python3
"""The library's areas are layers (docs/architecture.md): a file of an area includes headers of its own area
and of the areas below it, never of one above. Checks every include of include/cfq/AREA/ and src/AREA/ and
prints each that runs up the layers; exit 1 when there is one. CTest runs it (layers.includes).

    check_layers.py [SOURCE_DIR]
"""

import pathlib
import re
import sys

# Lowest first: core (files, records, random numbers), scenario (parsing into config structs), discretisation
# (the lattice S and the macro-states M), world (the X level: Box2D and the grid world), learning (the learners
# and the flow), experiment (runs, outputs, and the front door that loads a scenario with every check).
LAYERS = ["core", "scenario", "discretisation", "world", "learning", "experiment"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"cfq/([a-z_]+)/')


def area_of(path, root):
    parts = path.relative_to(root).parts
    if parts[0] == "include":
        return parts[2] if len(parts) > 3 else None
    return parts[1] if len(parts) > 2 else None


def violations(root):
    found = []
    for path in sorted(list((root / "include" / "cfq").rglob("*.hpp")) + list((root / "src").rglob("*.cpp"))):
        area = area_of(path, root)
        if area not in LAYERS:
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            match = INCLUDE.match(line)
            if match and match.group(1) in LAYERS and LAYERS.index(match.group(1)) > LAYERS.index(area):
                found.append(f"{path.relative_to(root)}:{number}: {area} includes {match.group(1)}, a layer "
                             f"above it ({' < '.join(LAYERS)})")
    return found


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    found = violations(root)
    for line in found:
        print(line)
    if found:
        return 1
    print(f"no include runs up the layers {' < '.join(LAYERS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
