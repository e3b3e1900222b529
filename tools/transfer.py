#!/usr/bin/env python3
"""The flow reused across tasks (the paper's Section 3; docs/transfer.md).

Runs a sequence of scenarios with `cfq run`, in order: the first task learns the compulsory flow on-line; the
later ones read it (learning.flow.source: file). Before each later task it checks that every flow file the
task names exists, and says which earlier task writes it when one does not. Then it reports, per task and
variant, the episodes until the mean steps per block (over runs) fall below FACTOR x the optimum, with the
per-run median and the final steps.

  tools/transfer.py                                  # scenarios/transfer/task-{1..4}.yaml
  tools/transfer.py --cfq build/cfq --factor 1.5 --table docs/figures/transfer.md FILE...
  tools/transfer.py --check FILE...                  # only: does each task find the flows it names?

Only the standard library, so it reads a task's `output: {dir: ...}` and its flow files (`file: ...flow.txt`)
from the text in the forms scenarios/transfer uses, not through a YAML parser. Run from the repository's root
(flow files are relative to the scenario files, outputs to the working directory).
"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys

DEFAULT_TASKS = [f"scenarios/transfer/task-{n}.yaml" for n in range(1, 5)]


def flow_files(scenario):
    """The flow files a scenario names, resolved against its folder (as cfq's loader does)."""
    folder = os.path.dirname(scenario)
    with open(scenario, encoding="utf-8") as f:
        text = f.read()
    return [os.path.normpath(os.path.join(folder, m)) for m in re.findall(r"file:\s*([^\s,}]+flow\.txt)", text)]


def output_dir(scenario):
    """The scenario's output.dir, absolute (cfq takes it relative to the working directory)."""
    with open(scenario, encoding="utf-8") as f:
        m = re.search(r"output:\s*\{dir:\s*([^\s,}]+)", f.read())
    return os.path.abspath(m.group(1)) if m else None


def writer_of(path, earlier):
    """The earlier task whose output folder holds `path`, or None."""
    target = os.path.abspath(path)
    return next((e for e in earlier if output_dir(e) and target.startswith(output_dir(e) + os.sep)), None)


def check_inputs(scenario, earlier, planned):
    """Exits with status 2 naming a flow file the task needs that does not exist and which earlier task
    writes it. With `planned`, a file an earlier task of the sequence will write counts as there."""
    for path in flow_files(scenario):
        writer = writer_of(path, earlier)
        if os.path.isfile(path) or (planned and writer):
            continue
        hint = f"task {writer} writes it: run it first" if writer else "no earlier task of the sequence writes it"
        print(f"{scenario}: learning.flow.file: '{path}' does not exist ({hint})", file=sys.stderr)
        sys.exit(2)


def reach(rows, optimum, factor):
    """First block end where the mean over runs falls to factor x optimum; per-run first block ends."""
    by_block = {}
    per_run = {}
    for r in rows:
        end = int(r["block_end_episode"])
        steps = float(r["mean_steps"])
        by_block.setdefault(end, []).append(steps)
        run = int(r["run"])
        if steps <= factor * optimum and run not in per_run:
            per_run[run] = end
    mean_reach = next((end for end in sorted(by_block) if statistics.mean(by_block[end]) <= factor * optimum), None)
    runs = sorted({int(r["run"]) for r in rows})
    never = [run for run in runs if run not in per_run]
    return mean_reach, [per_run[run] for run in runs if run in per_run], len(never)


def report(scenario, factor):
    out = output_dir(scenario)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    with open(os.path.join(out, "curves.csv"), encoding="utf-8") as f:
        curves = list(csv.DictReader(f))
    lines = []
    for v in summary["variants"]:
        optimum = v["reference"]["optimal_mean_steps"]
        rows = [r for r in curves if r["variant"] == v["name"]]
        mean_reach, per_run, never = reach(rows, optimum, factor)
        final = v["final"]
        median = statistics.median(per_run) if per_run else None
        lines.append(
            f"| {os.path.basename(scenario)} | {v['name']} | {optimum:.1f} | "
            f"{mean_reach if mean_reach is not None else 'never'} | "
            f"{median if median is not None else '-'}{f' ({never} never)' if never else ''} | "
            f"{final['mean_steps']:.1f} +- {final['mean_steps_stderr']:.1f} |")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tasks", nargs="*", default=DEFAULT_TASKS)
    parser.add_argument("--cfq", default="build/cfq")
    parser.add_argument("--factor", type=float, default=1.5)
    parser.add_argument("--table", help="also write the table (Markdown) here")
    parser.add_argument("--resume", action="store_true", help="keep completed runs (cfq run --resume)")
    parser.add_argument("--check", action="store_true", help="only check that every task finds its flows")
    args = parser.parse_args()
    if args.check:
        for i, task in enumerate(args.tasks):
            check_inputs(task, args.tasks[:i], planned=True)
        print(f"the sequence of {len(args.tasks)} tasks finds every flow it names")
        return
    lines = [f"| task | variant | optimum | episodes to {args.factor}x (mean curve) | per-run median | final steps |",
             "| --- | --- | ---: | ---: | ---: | ---: |"]
    for i, task in enumerate(args.tasks):
        check_inputs(task, args.tasks[:i], planned=False)
        mode = "--resume" if args.resume else "--force"
        subprocess.run([args.cfq, "run", task, mode, "--no-plots", "--quiet"], check=True, stdout=subprocess.DEVNULL)
        lines += report(task, args.factor)
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.table:
        with open(args.table + ".tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(args.table + ".tmp", args.table)


if __name__ == "__main__":
    main()
