#!/usr/bin/env bash
# Budget 4 of docs/performance.md: wall time and peak memory of the full grid-world reproduction, the paper's
# Figures 9, 10 and 11 at 200 runs x 10,000 episodes (with the Best-Q references), from an empty cache.
#   tools/bench/reproduction.sh [BUILD_DIR]       (RUNS=N for a quick check with N runs instead of 200)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=()
[ -n "${RUNS:-}" ] && runs=(--runs "$RUNS" --set experiment.reference.best_q.episodes=1000)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
start=$(date +%s)
peak=0
for fig in 9 10 11; do
  /usr/bin/time -f '%M %e' -o "$out/time-$fig" "$build/cfq" run "scenarios/paper/fig$fig.yaml" --quiet --no-plots \
    --out "$out/fig$fig" --set output.cache="$out/cache" "${runs[@]}" > "$out/fig$fig.txt"
  read -r kb seconds < "$out/time-$fig"
  awk -v f="$fig" -v s="$seconds" -v k="$kb" 'BEGIN { printf "fig%s: %6.1f s, peak %6.1f MB\n", f, s, k / 1024 }'
  [ "$kb" -gt "$peak" ] && peak=$kb
done
end=$(date +%s)
awk -v s="$((end - start))" -v k="$peak" \
  'BEGIN { printf "full grid reproduction: %d s wall, peak memory %.1f MB\n", s, k / 1024 }'
