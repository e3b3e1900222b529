#!/usr/bin/env bash
# closed_pipe.sh CFQ SCENARIO OUT: `cfq flow SCENARIO | head -1` ends quietly: cfq exits 0 or 141 (SIGPIPE, the
# convention), and nothing on stderr (no Python traceback, no "drawing the figures failed"); the figure is drawn.
cfq=$1
scenario=$2
out=$3
rm -rf "$out"
errors=$(mktemp)
"$cfq" flow "$scenario" --out "$out" 2>"$errors" | head -1 >/dev/null
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ] && [ "$status" -ne 141 ]; then
  printf 'cfq exited %s\n' "$status"
  cat "$errors"
  exit 1
fi
if [ -s "$errors" ]; then
  printf 'stderr is not empty:\n'
  cat "$errors"
  exit 1
fi
rm -f "$errors"
if [ ! -s "$out/flow.png" ]; then
  printf '%s/flow.png was not drawn\n' "$out"
  exit 1
fi
