#!/usr/bin/env bash
# check.sh CFQ SCENARIO WORK: `mpirun -np 2 cfq run` against one process, on the grid house with a Best-Q
# reference: the same bytes (timing aside), a run resumed under another number of ranks, progress over all
# ranks' jobs, and a failing rank that ends the whole job with its error instead of a hang.
set -euo pipefail
cfq=$1
scenario=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
# Running as root (CI) needs Open MPI's consent; two ranks on however many cores there are need oversubscribe.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --oversubscribe -np 2)
args=(--episodes 60 --set physics.backend=grid --no-plots --quiet --threads 1
      --set "experiment.reference.best_q={episodes: 50, eval_episodes: 10}")
untimed() {  # summary.json without its timing
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d.pop('timing',None); [v.pop('timing',None) for v in d['variants']]; print(json.dumps(d, sort_keys=True))" "$1"
}
same() {  # same DIR_A DIR_B
  cmp "$1/curves.csv" "$2/curves.csv"
  cmp "$1/config.yaml" "$2/config.yaml"
  [ "$(untimed "$1/summary.json")" = "$(untimed "$2/summary.json")" ]
}

"$cfq" run "$scenario" "${args[@]}" --runs 5 --out "$work/one" > /dev/null
"${mpi[@]}" "$cfq" run "$scenario" "${args[@]}" --runs 5 --out "$work/two" > /dev/null
same "$work/one" "$work/two"
echo "mpirun -np 2 wrote the same outputs as one process"

# Two runs in one process, then the rest under two ranks with --resume: as if run whole.
"$cfq" run "$scenario" "${args[@]}" --runs 2 --out "$work/resumed" > /dev/null
"${mpi[@]}" "$cfq" run "$scenario" "${args[@]}" --runs 5 --resume --out "$work/resumed" > /dev/null
same "$work/one" "$work/resumed"
echo "a run resumed under 2 ranks ended the same"

# The progress line counts every rank's jobs (25 runs: 5 variants x 5), and a run
# resumed whole says so.
loud=(--episodes 60 --set physics.backend=grid --no-plots --threads 1 --runs 5)
"${mpi[@]}" "$cfq" run "$scenario" "${loud[@]}" --out "$work/progress" 2> "$work/progress.txt" > /dev/null
grep -q "cfq run: 100%  runs 25/25  " "$work/progress.txt"
"${mpi[@]}" "$cfq" run "$scenario" "${loud[@]}" --resume --out "$work/progress" 2> "$work/resumed.txt" > /dev/null
grep -q "cfq run: 100%  runs 25/25 (25 resumed)" "$work/resumed.txt"
[ -z "$(find "$work/progress" -name '.progress-rank-*')" ]
echo "progress counted all 25 runs over 2 ranks, and the 25 resumed"

# Rank 0 refuses the folder (it holds results); rank 1 must not wait for it.
set +e
timeout 120 "${mpi[@]}" "$cfq" run "$scenario" "${args[@]}" --runs 5 --out "$work/one" > "$work/fail.txt" 2>&1
code=$?
set -e
[ "$code" -ne 0 ] && [ "$code" -ne 124 ]
grep -q "already holds results" "$work/fail.txt"
grep -q "other rank(s) failed" "$work/fail.txt"
echo "a failing rank ended the job with exit $code and its error"
