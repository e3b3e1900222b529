#!/usr/bin/env bash
# box2d_floors.sh [RUNS] [OUT] [-- cfq run options...]: the Box2D floors study of docs/maps.md. Runs every file
# of scenarios/floors/box2d (CFQ, the planner and planner-ground, 300 episodes, 100 greedy episodes per run
# after learning) with RUNS runs (default 16) into OUT/NAME, then prints the table: time to the goal, success
# (reached with no contact), contacts, SCT, the greedy episodes, both planners, CFQ over planner-ground.
# PLANNERS=DIR reads both planners from an earlier study's DIR/NAME instead (run this one with --variant cfq):
# CFQ with its own commands against the planners with theirs, each at its best (docs/algorithms.md, D6).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cfq=${CFQ:-$root/build/cfq}  # CFQ=path: a frozen binary, so that a rebuild during the study changes nothing
runs=${1:-16}
out=${2:-results/box2d-floors}
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift
for file in "$root"/scenarios/floors/box2d/*.yaml; do
  name=$(basename "$file" .yaml)
  # The benchmark's floors read their maps from ../shared/maps/ipa beside the repository (docs/maps.md).
  status=0
  "$cfq" check "$file" > /dev/null 2>&1 || status=$?
  if [ "$status" -eq 2 ]; then
    echo "box2d_floors.sh: $name left out: $("$cfq" check "$file" 2>&1 | head -1)" >&2
    continue
  fi
  "$cfq" run "$file" --runs "$runs" --force --no-plots --quiet --out "$out/$name" \
    --set experiment.evaluation=100 "$@" > /dev/null
done
/usr/bin/python3 - "$out" "${PLANNERS:-}" <<'PY'
import json, math, os, sys
out, planners = sys.argv[1], sys.argv[2] or sys.argv[1]
def share(x):
    return "100%" if x >= 1 else f"{math.floor(1000 * x) / 10:.1f}%"
print("| floor | M | CFQ time (s) | success | contacts | SCT | greedy | planner | planner-ground | CFQ / planner-ground |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
logs = []
for name in sorted(os.listdir(out)):
    path = os.path.join(out, name, "summary.json")
    if not os.path.exists(path):
        continue
    v = {x["name"]: x for x in json.load(open(path))["variants"]}
    w = {x["name"]: x for x in json.load(open(os.path.join(planners, name, "summary.json")))["variants"]}
    c, p, g = v["cfq"], w["planner"]["final"], w["planner-ground"]["final"]
    f, e = c["final"], c.get("evaluation", {})
    ratio = f["mean_time_s"] / g["mean_time_s"]
    logs.append(math.log(ratio))
    print(f"| {name} | {c['macro_states']} | {f['mean_time_s']:.2f} +- {f['mean_time_s_stderr']:.2f} | "
          f"{share(f['success'])} | {f['contacts']:.3f} | {f['sct']:.3f} | "
          f"{e.get('mean_time_s', 0):.2f} s, {share(e.get('success', 0))} | "
          f"{p['mean_time_s']:.2f} s, {share(p['success'])} | {g['mean_time_s']:.2f} s, {share(g['success'])} | "
          f"{ratio:.2f} |")
print(f"geometric mean of CFQ / planner-ground: {math.exp(sum(logs) / len(logs)):.3f}")
PY
