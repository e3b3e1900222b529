#!/usr/bin/env bash
# variant.sh CFQ SCENARIO OUT: `cfq run --variant A --variant B` runs those two variants of the file and no other:
# summary.json lists exactly them, in the file's order.
cfq=$1
scenario=$2
out=$3
"$cfq" run "$scenario" --variant cfq-16 --variant q-100x100 --runs 1 --episodes 5 --set physics.backend=grid \
  --no-plots --quiet --force --out "$out" >/dev/null || exit 1
names=$(sed -n 's/^ *"name": *"\([^"]*\)".*/\1/p' "$out/summary.json" | paste -sd, -)
if [ "$names" != "q-100x100,cfq-16" ]; then
  printf 'expected the variants q-100x100,cfq-16 in summary.json, got %s\n' "$names"
  exit 1
fi
