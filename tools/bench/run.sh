#!/usr/bin/env bash
# The whole benchmark table of docs/performance.md in one command: budgets 1-3 (Google Benchmark, medians of 5) and
# budget 4 (the full grid reproduction's wall time and peak memory, about 10 minutes).
#   tools/bench/run.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
"$build/cfq_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
tools/bench/reproduction.sh "$build"
