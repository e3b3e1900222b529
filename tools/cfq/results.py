"""Reading a cfq output directory (what `cfq run` writes: summary.json, config.yaml, maps/VARIANT.csv,
traces/VARIANT.csv, figures/) as plain data, for tools/cfq/report.py and tools/cfq/replay.py. Standard library and
numpy only."""

import csv
import importlib.util
import json
import math
import os


def pyplot(script):
    """matplotlib.pyplot on the Agg backend. When the Python running `script` lacks matplotlib and Debian's
    /usr/bin/python3 has it (python3 on PATH can be another Python), the script runs itself again with that one;
    else it exits naming the package."""
    import sys
    try:
        import matplotlib
    except ImportError:
        debian = "/usr/bin/python3"
        if os.path.exists(debian) and os.path.realpath(sys.executable) != os.path.realpath(debian):
            os.execv(debian, [debian] + sys.argv)
        sys.exit(f"{script}: matplotlib is missing (Debian: apt-get install python3-matplotlib)")
    matplotlib.use("Agg")
    import matplotlib.pyplot
    return matplotlib.pyplot


class InputError(Exception):
    """A directory or file that is not what cfq writes: the scripts print it as one line and exit 2."""


class OutputError(Exception):
    """An output that could not be written (a missing folder, a read-only or full disk, ffmpeg failing): one
    line naming the path and the errno's name, exit 3, as cfq's own writers (docs/reliability.md)."""


# The errors a reader raises on data that is not what cfq writes: a JSON list for a map, a renamed key, text
# for a number, random bytes, a file nested past Python's recursion limit.
DATA_ERRORS = (KeyError, TypeError, ValueError, IndexError, AttributeError, RecursionError, OverflowError,
               UnicodeDecodeError, csv.Error)


class reading:
    """`with reading(path):` turns what a reader raises on damaged data into InputError("PATH: ...") (one line,
    exit 2), and a read that fails into the same with the system's reason."""

    def __init__(self, path):
        self.path = path

    def __enter__(self):
        return self

    def __exit__(self, kind, error, traceback):
        if kind is None or issubclass(kind, (InputError, OutputError)):
            return False
        if issubclass(kind, OSError):
            raise InputError(f"{self.path}: cannot be read: {os_reason(error)}") from None
        if issubclass(kind, MemoryError):
            raise InputError(f"{self.path}: too large to read") from None
        if issubclass(kind, DATA_ERRORS):
            text = str(error).splitlines()[0][:200] if str(error) else ""
            raise InputError(f"{self.path}: not as cfq writes it ({kind.__name__}: {text})") from None
        return False


def os_reason(error):
    """An OSError's reason with its errno's name: "No space left on device (ENOSPC)"."""
    import errno
    name = errno.errorcode.get(error.errno) if error.errno is not None else None
    reason = error.strerror or str(error)
    return f"{reason} ({name})" if name else reason


def make_folder(folder):
    """os.makedirs(folder), an OSError an OutputError naming it (exit 3)."""
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        raise OutputError(f"cannot write '{folder}': {os_reason(e)}") from None


def write_output(path, write):
    """write(tmp) then tmp renamed to path, so that a reader never sees half a file and a failure leaves none;
    an OSError is an OutputError naming the path, exit 3."""
    tmp = f"{path}.tmp.{os.getpid()}{os.path.splitext(path)[1]}"
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as e:
        raise OutputError(f"cannot write '{path}': {os_reason(e)}") from None
    finally:
        if os.path.exists(tmp):
            try:
                os.remove(tmp)
            except OSError:
                pass


def run_script(main, label):
    """main(sys.argv), as every drawing script ends: an InputError is one line `LABEL: what is wrong` and exit
    2, an OutputError one line and exit 3; a reader that went away (`| head -1`) ends it quietly, what it wrote
    being complete."""
    import sys
    try:
        main(sys.argv)
        sys.stdout.flush()
    except InputError as e:
        print(f"{label}: {e}", file=sys.stderr)
        sys.exit(2)
    except OutputError as e:
        print(f"{label}: {e}", file=sys.stderr)
        sys.exit(3)
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(0)


def file_name(variant):
    """A variant's name as the runner names its files (scenario/variant_file_name.cpp): ASCII letters, digits
    and -_. kept, every other byte of its UTF-8 _ (so "é", two bytes, is "__"), and a leading _ where the name
    would be empty or start with a dot."""
    safe = b"-_.0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
    name = "".join(chr(b) if b in safe else "_" for b in variant.encode("utf-8"))
    return "_" + name if not name or name[0] == "." else name


def load_picture():
    """python/cfq/picture.py (render()'s drawing) by its path: beside this script when installed
    (PREFIX/share/cfq), in the source tree's python/cfq otherwise. It needs numpy only."""
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "picture.py"), os.path.join(here, "..", "..", "python", "cfq", "picture.py")):
        if os.path.exists(candidate):
            spec = importlib.util.spec_from_file_location("cfq_picture", candidate)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            return module
    raise InputError(f"picture.py not found beside {here} nor in the source tree's python/cfq")


def csv_rows(path):
    """The rows of a CSV file with a header, one at a time (a map of a million cells is never held whole)."""
    with open(path, newline="") as f:
        yield from csv.DictReader(f)


def read_rows(path):
    """A small CSV file's rows as dicts (sweep.csv; a map file is read as MapColumns)."""
    return list(csv_rows(path))


SUMMARY_BYTES = 64 * 1024 * 1024


def read_summary(out):
    """summary.json, checked for what the readers take from it: a map with a list of variants, each a map with
    a name, a backend and a robot radius (the rest is checked where it is read, `with reading(path)`)."""
    path = os.path.join(out, "summary.json")
    if not os.path.isfile(path):
        raise InputError(f"{out}: no summary.json here (not an output directory of cfq run)")
    # A summary is kilobytes (a few MB with many incidents): a larger file is refused before it is read.
    if os.path.getsize(path) > SUMMARY_BYTES:
        raise InputError(f"{path}: {os.path.getsize(path):,} bytes, above the {SUMMARY_BYTES:,} of any summary of cfq")
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except RecursionError:
        raise InputError(f"{path}: nests too deep to be a summary of cfq run") from None
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: cannot be read as JSON ({e})") from None
    if not isinstance(summary, dict) or not isinstance(summary.get("variants"), list):
        raise InputError(f"{path}: has no list of variants")
    for i, v in enumerate(summary["variants"]):
        if not isinstance(v, dict) or not isinstance(v.get("name"), str) or not isinstance(v.get("backend"), str):
            raise InputError(f"{path}: variants[{i}] is not a variant with a name and a backend")
        radius = v.get("robot_radius", 0.15)
        if isinstance(radius, bool) or not isinstance(radius, (int, float)) or not 0 < radius <= 10:
            raise InputError(f"{path}: variants[{i}].robot_radius is not a radius in (0, 10] m")
        cells = v.get("lattice_cells")
        if cells is not None and not (isinstance(cells, list) and len(cells) == 2 and
                                      all(isinstance(c, int) and 1 <= c <= 100000 for c in cells)):
            raise InputError(f"{path}: variants[{i}].lattice_cells is not [cols, rows]")
    return summary


LIVE_CURVES = "curves.live.csv"


def live_summary(out):
    """The curves of a run under way or stopped (OUT/curves.live.csv, which cfq run rewrites as blocks complete
    and removes at the end) as summary.json's variants hold them: per variant its name, runs so far, block and
    curve, each block's means over the runs that reached it with their standard errors, as the runner computes
    them. None where there is no such file."""
    path = os.path.join(out, LIVE_CURVES)
    if not os.path.isfile(path):
        return None
    if os.path.getsize(path) > SUMMARY_BYTES:
        raise InputError(f"{path}: {os.path.getsize(path):,} bytes, above the {SUMMARY_BYTES:,} of any live curves")
    blocks = {}  # variant -> block_end -> key -> values over runs
    runs = {}
    with reading(path):
        for row in csv_rows(path):
            name = row["variant"]
            runs.setdefault(name, set()).add(int(row["run"]))
            values = blocks.setdefault(name, {}).setdefault(int(row["block_end_episode"]), {})
            for key, text in row.items():
                if key not in ("variant", "run", "block_end_episode"):
                    values.setdefault(key, []).append(float(text))
    variants = []
    for name, by_end in blocks.items():
        curve = []
        for end in sorted(by_end):
            point = {"block_end_episode": end, "runs": len(next(iter(by_end[end].values()), []))}
            for key, values in by_end[end].items():
                n = len(values)
                mean = sum(values) / n
                point[key] = mean
                point[key + "_stderr"] = (math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1) / n)
                                          if n > 1 else 0.0)
            curve.append(point)
        ends = sorted(by_end)
        variants.append({"name": name, "runs": len(runs[name]), "block": ends[0] if ends else 0, "curve": curve})
    return {"variants": variants, "live": True}


def continuous_time(variant):
    """Whether the variant's time is in seconds: its backend's traits in summary.json (older outputs: the time
    unit, or the backend's name)."""
    traits = variant.get("backend_traits")
    if isinstance(traits, dict) and "continuous_time" in traits:
        return bool(traits["continuous_time"])
    return variant.get("time_unit", "s" if variant.get("backend") == "box2d" else "steps") == "s"


def on_macro_states(variant):
    """Whether the variant's tables are over the macro-states (its learner's traits; older outputs say it at the
    top level, and before that every learner but Q-learning and the planners had them)."""
    traits = variant.get("learner_traits")
    if isinstance(traits, dict) and "tables_on_macro_states" in traits:
        return bool(traits["tables_on_macro_states"])
    if "tables_on_macro_states" in variant:
        return bool(variant["tables_on_macro_states"])
    return variant.get("algorithm") not in ("q", "planner", "planner-ground")


def scenario_name(out):
    """The scenario's name from an output's config.yaml (its first `name:` line); the folder's name where the
    file is missing or damaged (random bytes) or has no such line."""
    try:
        with open(os.path.join(out, "config.yaml"), encoding="utf-8") as f:
            for line in f:
                if line.startswith("name:"):
                    return line.split(":", 1)[1].strip().strip('"')[:128]
    except (OSError, UnicodeDecodeError):
        pass
    return os.path.basename(os.path.normpath(out))


class MapColumns:
    """A map file (maps/VARIANT.csv of cfq run, cells.csv of cfq map) read in one streaming pass into numpy
    arrays over the lattice, cell = row * cols + col: a floor of a million cells takes tens of MB, where rows
    held as dicts took GBs. Columns a file lacks take their default (an older map file has no kind or start)."""

    KINDS = ("free", "wall", "unknown", "cut_off")
    INTEGERS = {"free": 0, "goal": 0, "patch": -1, "macro_state": -1, "colour": -1, "greedy_action": -1}

    def __init__(self, path, lattice_cells=None):
        """lattice_cells: the [cols, rows] of the lattice the file must describe (summary.json's), checked row
        by row, so that a cell index or a row count beyond it is refused before anything is allocated for it."""
        with reading(path):
            self._read(path, lattice_cells)

    def _read(self, path, lattice_cells):
        import numpy as np
        from array import array
        where = {"col": array("i"), "row": array("i")}
        xy = {"x": array("d"), "y": array("d")}
        values = {key: array("i") for key in (*self.INTEGERS, "kind", "start")}
        names = {}
        limit = lattice_cells[0] * lattice_cells[1] if lattice_cells else None
        # csv.reader with the header's positions rather than a dict per row: the same checks at a third of
        # the time (a report draws four maps of a floor; issue 34's figure budget).
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None) or []
            at = {key: i for i, key in enumerate(header)}
            i_col, i_row, i_x, i_y = at["col"], at["row"], at["x"], at["y"]
            integers = [(values[key], at.get(key), default) for key, default in self.INTEGERS.items()]
            i_kind, i_free, i_start, i_patch_name = at.get("kind"), at.get("free"), at.get("start"), at.get("patch_name")
            cols, rows, xs, ys = where["col"], where["row"], xy["x"], xy["y"]
            kinds, starts, patches = values["kind"], values["start"], values["patch"]
            for r in reader:
                c, w = int(r[i_col]), int(r[i_row])
                cols.append(c)
                rows.append(w)
                if limit is not None:
                    if not (0 <= c < lattice_cells[0] and 0 <= w < lattice_cells[1]):
                        raise InputError(f"{path}: cell ({c}, {w}) is outside the "
                                         f"{lattice_cells[0]} x {lattice_cells[1]} lattice of summary.json")
                    if len(cols) > limit:
                        raise InputError(f"{path}: more rows than the {lattice_cells[0]} x {lattice_cells[1]} "
                                         f"lattice of summary.json has cells")
                for column, i, key in ((xs, i_x, "x"), (ys, i_y, "y")):
                    value = float(r[i])
                    if not math.isfinite(value) or abs(value) > 1e5:
                        raise InputError(f"{path}: {key} {r[i]} is no coordinate of a cell")
                    column.append(value)
                for column, i, default in integers:
                    text = r[i] if i is not None else ""
                    column.append(int(text) if text != "" else default)
                kind = (r[i_kind] if i_kind is not None else "") or (
                    "free" if i_free is not None and r[i_free] == "1" else "wall")
                kinds.append(self.KINDS.index(kind) if kind in self.KINDS else 1)
                starts.append(1 if i_start is not None and r[i_start] == "1" else 0)
                if patches[-1] >= 0:
                    names[patches[-1]] = (r[i_patch_name] if i_patch_name is not None else "") or f"patch {patches[-1]}"
        if not where["col"]:
            raise InputError(f"{path}: an empty map file")
        col = np.frombuffer(where["col"], dtype=np.int32)
        row = np.frombuffer(where["row"], dtype=np.int32)
        self.cols, self.rows = int(col.max()) + 1, int(row.max()) + 1
        # cfq's own lattice limit (docs/reliability.md): a damaged index is refused, not allocated for.
        if int(col.min()) < 0 or int(row.min()) < 0 or self.cols * self.rows > 4_000_000:
            raise InputError(f"{path}: cell indices up to ({self.cols - 1}, {self.rows - 1}) are no lattice of cfq's")
        x, y = np.frombuffer(xy["x"]), np.frombuffer(xy["y"])
        dx = (x.max() - x.min()) / max(self.cols - 1, 1)
        dy = (y.max() - y.min()) / max(self.rows - 1, 1)
        # [xmin, xmax, ymin, ymax] of the cells' squares, as matplotlib's imshow takes it.
        self.extent = [float(x.min() - dx / 2), float(x.max() + dx / 2), float(y.min() - dy / 2),
                       float(y.max() + dy / 2)]
        n = self.cols * self.rows
        index = row.astype(np.int64) * self.cols + col
        self.col = np.arange(n) % self.cols
        self.row = np.arange(n) // self.cols
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.x[index], self.y[index] = x, y
        for key, default in (*self.INTEGERS.items(), ("kind", 1), ("start", 0)):
            column = np.full(n, default, dtype=np.int64)
            column[index] = np.frombuffer(values[key], dtype=np.int32)
            setattr(self, key, column)
        self.patch_names = [names.get(p, f"patch {p}") for p in range(max(names, default=-1) + 1)]

    def image(self, layer):
        """A per-cell array (n, ...) as an image with the top row first (imshow's origin upper)."""
        return layer.reshape(self.rows, self.cols, *layer.shape[1:])[::-1]


class Maps:
    """The map files of an output, each read once (MapColumns): the figures and the report of one cfq run share
    them, four variants' maps of a floor being most of their reading time (issue 34's figure budget)."""

    def __init__(self):
        self._read = {}

    def columns(self, path, lattice_cells=None):
        key = (os.path.abspath(path), tuple(lattice_cells) if lattice_cells else None)
        if key not in self._read:
            self._read[key] = MapColumns(path, lattice_cells)
        return self._read[key]


class Floor:
    """A variant's lattice as its map file (maps/VARIANT.csv) has it: the picture's description and cell layers
    and the start cells, as numpy arrays."""

    def __init__(self, path, robot_radius, lattice_cells=None, maps=None):
        import numpy as np
        m = (maps or Maps()).columns(path, lattice_cells)
        kind = m.kind
        self.bounds = (m.extent[0], m.extent[2], m.extent[1], m.extent[3])
        wall = np.where(kind == 0, 0, np.where(kind == 3, 2, 1)).astype(np.uint8)
        start = m.start == 1
        self.starts = [(float(x), float(y)) for x, y in zip(m.x[start], m.y[start])]
        self.patch_names = m.patch_names
        self.description = {"cols": m.cols, "rows": m.rows, "patches": self.patch_names, "bounds": self.bounds,
                            "robot_radius": robot_radius}
        self.cells = {"wall": wall, "goal": m.goal == 1, "patch": m.patch}
        self.start = start  # the cells an episode may start in


def read_floor(out, variant, robot_radius, lattice_cells=None, maps=None):
    path = os.path.join(out, "maps", file_name(variant) + ".csv")
    if not os.path.isfile(path):
        return None
    return Floor(path, robot_radius, lattice_cells, maps)


def read_episodes(out, variant, bound=None):
    """The greedy episodes of a variant's first run (traces/VARIANT.csv): per episode the times, positions,
    who chose each decision, whether it reached the goal, and a differential drive's headings ("theta", rad;
    None for a holonomic robot, whose trace has no theta column). [] when there is no trace. bound: the
    summary's variant, whose traced_episodes and max_steps bound the rows read (a file longer is refused at the
    first row beyond, before it is held)."""
    path = os.path.join(out, "traces", file_name(variant) + ".csv")
    if not os.path.isfile(path):
        return []
    limit = None
    if bound is not None and isinstance(bound.get("traced_episodes"), int) and isinstance(bound.get("max_steps"), int):
        limit = bound["traced_episodes"] * (bound["max_steps"] + 1)
    with reading(path):
        return read_trace(path, limit)


def read_trace(path, limit=None):
    episodes = {}
    for number, r in enumerate(csv_rows(path)):
        if limit is not None and number >= limit:
            raise InputError(f"{path}: more rows than summary.json's traced episodes can hold ({limit})")
        values = {key: float(r[key]) for key in ("t", "x", "y", "theta") if key in r}
        for key, value in values.items():
            # A position far off any floor (a row of 1e308) would be drawn at an unbounded scale.
            if not (math.isfinite(value) and abs(value) <= 1e6):
                raise InputError(f"{path}: {key} {r[key]} in episode {r['episode']} is not what cfq writes")
        e = episodes.setdefault(r["episode"], {"t": [], "x": [], "y": [], "mode": [], "reached": False,
                                               "collisions": 0, "theta": [] if "theta" in r else None})
        for key in ("t", "x", "y") + (("theta",) if e["theta"] is not None else ()):
            e[key].append(values[key])
        e["mode"].append(r.get("mode", ""))
        e["collisions"] += r.get("collided") == "1"
        e["reached"] = e["reached"] or r.get("terminated") == "1"
    return [episodes[k] for k in sorted(episodes, key=int)]


def heading_at(episode, t):
    """A differential drive's heading at time t of an episode (rad), turned from one recorded decision's to the
    next's the short way round; None for a holonomic robot."""
    if episode.get("theta") is None:
        return None
    _, _, lo = position_at(episode, t)
    hi = min(lo + 1, len(episode["t"]) - 1)
    span = episode["t"][hi] - episode["t"][lo]
    w = 0.0 if span <= 0 else min(1.0, max(0.0, (t - episode["t"][lo]) / span))
    turn = math.remainder(episode["theta"][hi] - episode["theta"][lo], 2 * math.pi)
    return episode["theta"][lo] + w * turn


def position_at(episode, t):
    """The robot's position at time t of an episode, between the recorded decisions linearly."""
    ts = episode["t"]
    if t <= ts[0]:
        return episode["x"][0], episode["y"][0], 0
    if t >= ts[-1]:
        return episode["x"][-1], episode["y"][-1], len(ts) - 1
    lo, hi = 0, len(ts) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ts[mid] <= t:
            lo = mid
        else:
            hi = mid
    span = ts[hi] - ts[lo]
    w = 0.0 if span <= 0 or math.isclose(span, 0.0) else (t - ts[lo]) / span
    return (episode["x"][lo] + w * (episode["x"][hi] - episode["x"][lo]),
            episode["y"][lo] + w * (episode["y"][hi] - episode["y"][lo]), lo)
