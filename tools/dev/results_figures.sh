#!/usr/bin/env bash
# results_figures.sh [OUT]: the figures and screenshots of docs/results.md, regenerated from the main job
# (issue 34: documented figures drifted from what the command gives). Runs `cfq run scenarios/house.yaml` into
# OUT (default results/house), copies its figures to docs/figures/results/, and takes the report's screenshots
# in headless Chromium as tests/report/check.sh loads the page: the summary (the top of the page) and a replay
# half way through its episode (#seek=0.5), and a frame of `cfq replay`.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/results/house}
docs=$root/docs/figures/results
cfq=$root/build/cfq
"$cfq" run "$root/scenarios/house.yaml" --force --quiet --out "$out" > /dev/null
for figure in curves policy-cfq-16 macro-cfq-16 flow-cfq-16; do cp "$out/figures/$figure.png" "$docs/$figure.png"; done
browser=$(command -v chromium)
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
shot() {  # shot FILE WIDTH HEIGHT HASH
  "$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$profile" --hide-scrollbars \
    --window-size="$2,$3" --virtual-time-budget=10000 --screenshot="$1" "file://$out/report.html$4" > /dev/null 2>&1
}
shot "$docs/report-summary.png" 1100 1150 ""
# The replays' section, scrolled to (#show=replays), its episodes half way (#seek=0.5).
"$cfq" report "$out" > /dev/null  # the page with the script this checkout has
shot "$docs/report-replay.png" 1100 820 "#show=replays&seek=0.5"
"$cfq" replay "$out" cfq-16 --fps 2 --seconds 1 --out "$profile/frame.gif" > /dev/null
/usr/bin/python3 -c "import sys; from PIL import Image; im = Image.open(sys.argv[1]); im.seek(im.n_frames - 1); im.convert('RGB').save(sys.argv[2])" \
  "$profile/frame.gif" "$docs/replay-frame.png"
echo "results_figures.sh: docs/figures/results/ regenerated from $out"
