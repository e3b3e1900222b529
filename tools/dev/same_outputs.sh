#!/usr/bin/env bash
# same_outputs.sh CFQ_BEFORE CFQ_AFTER [WORK]: proves a refactoring left behaviour alone. For every scenario
# file shipped in scenarios/ (map descriptors aside), both programs run `cfq check --json` and a small
# `cfq run` (1 run x 3 episodes, 200 decisions at most, one thread, no figures); their exit codes, messages and
# every output file must be byte-identical (summary.json compared without its timing). Prints one line per
# file and a total; exits 1 at the first difference.
set -uo pipefail
before=$1
after=$2
work=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work/before" "$work/after"
mkdir -p "$work/before" "$work/after"
untimed() {
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d.pop('timing',None); [v.pop('timing',None) for v in d['variants']]; print(json.dumps(d, sort_keys=True))" "$1"
}
files=0
for file in $(cd "$root" && find scenarios -name '*.yaml' | sort); do
  grep -q '^image:' "$root/$file" && continue  # a map's descriptor (ROS map_server YAML), not a scenario
  name=$(echo "$file" | tr '/' '_')
  for side in before after; do
    program=$before
    [ "$side" = after ] && program=$after
    (cd "$root" && "$program" check "$file" --json > "$work/$side/$name.check" 2>&1; echo "exit $?" >> "$work/$side/$name.check")
    (cd "$root" && "$program" run "$file" --runs 1 --episodes 3 --threads 1 --no-plots --quiet --force \
       --set experiment.max_steps=200 --out "$work/$side/$name" > "$work/$side/$name.run" 2>&1
     echo "exit $?" >> "$work/$side/$name.run")
  done
  sed -i "s|$work/before|WORK|g; s|$work/after|WORK|g" "$work/before/$name.run" "$work/after/$name.run"
  for kind in check run; do
    if ! cmp -s "$work/before/$name.$kind" "$work/after/$name.$kind"; then
      echo "$file: cfq $kind printed differently:"; diff "$work/before/$name.$kind" "$work/after/$name.$kind" | head -5
      exit 1
    fi
  done
  if [ -d "$work/before/$name" ] || [ -d "$work/after/$name" ]; then
    if ! diff -r -q -x summary.json -x .cfq-lock "$work/before/$name" "$work/after/$name" > "$work/diff.txt"; then
      echo "$file: outputs differ:"; head -5 "$work/diff.txt"; exit 1
    fi
    if [ -f "$work/before/$name/summary.json" ] &&
       [ "$(untimed "$work/before/$name/summary.json")" != "$(untimed "$work/after/$name/summary.json")" ]; then
      echo "$file: summary.json differs beyond its timing"; exit 1
    fi
  fi
  echo "$file: same ($(tail -1 "$work/after/$name.run"))"
  files=$((files + 1))
done
echo "all $files scenario files: the same messages, exit codes and outputs"
