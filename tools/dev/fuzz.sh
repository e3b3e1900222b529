#!/usr/bin/env bash
# Builds the fuzz target with clang-14 (CFQ_FUZZ=ON) and fuzzes cfq's input readers for SECONDS (default 60),
# from a seed corpus made of the shipped scenarios, the bad corpus, the map images, run records and flow values.
#   tools/dev/fuzz.sh [SECONDS [BUILD_DIR]]   (needs clang-14 and libfuzzer-14-dev: CFQ_FUZZ=1 bash tools/setup.sh)
# Exits non-zero on a finding (libFuzzer saves the input as crash-* or leak-* in the working directory).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${2:-build-fuzz}
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCFQ_FUZZ=ON -DCFQ_BUILD_TESTS=OFF -DCFQ_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j2 --target cfq_fuzz >/dev/null
seeds="$build/fuzz-seeds"
corpus="$build/fuzz-corpus"
mkdir -p "$seeds" "$corpus"
n=0
seed() {  # seed SELECTOR FILE
  { printf "\\x$(printf '%02x' "$1")"; cat "$2"; } > "$seeds/$(printf '%04d' $n)"
  n=$((n + 1))
}
for f in scenarios/*.yaml scenarios/*/*.yaml tests/data/bad/*.yaml; do seed 0 "$f"; done
for f in tests/data/bad/support/*.pgm scenarios/maps/depot/depot_speed.pgm; do seed 1 "$f"; done
for f in scenarios/maps/depot/*.yaml tests/data/bad/support/*map*.yaml; do seed 3 "$f"; done
printf 'cfq-run 5 0 0 10 1 1\n1 1 2 3 -4 0 0 1\nfinal 1 2 3 -4 0 0 1\n' > "$build/record.txt"
seed 4 "$build/record.txt"
# A record of the fuzz target's shape (120 episodes in blocks of 25, a final window of 30), its checksum made
# to hold by the target: the parser and the checks behind the checksum.
{ echo "1200 5"; for end in 25 50 75 100; do echo "$end 25 10 1 -10 0 0 1"; done
  echo "120 20 10 1 -10 0 0 1"; echo "final 30 10 1 -10 0 0 1"; } > "$build/record-body.txt"
seed 6 "$build/record-body.txt"
for cell in $(seq 16); do echo "1 2 3 4 5 6 7 8"; done > "$build/flow-values.txt"
seed 7 "$build/flow-values.txt"
printf 'cfq-best-q 2 0 0 12.5 0\n' > "$build/best-q.txt"
seed 5 "$build/best-q.txt"
"$build/tests/fuzz/cfq_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -dict=tests/fuzz/yaml.dict \
  -print_final_stats=1 "$corpus" "$seeds"
