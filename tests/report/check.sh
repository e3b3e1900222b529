#!/usr/bin/env bash
# check.sh CFQ SCENARIOS WORK: the HTML report in a real browser, and the replays as files.
#  - cfq run writes OUT/report.html; headless Chromium loads it (#selftest moves every replay to its end): no
#    script error, every variant's replay drawn, a screenshot saved (WORK/report.png);
#  - cfq report rewrites it; cfq compare writes DIR/report.html, which loads without errors too;
#  - cfq replay writes a GIF (and an MP4 through ffmpeg) of the frames asked for.
set -euo pipefail
cfq=$1
scenarios=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
browser=$(command -v chromium || true)
if [ -z "$browser" ]; then
  echo "chromium is missing: bash tools/setup.sh installs Debian's chromium"
  exit 1
fi
load() {  # load PAGE: the page's <body> tag after its scripts ran
  "$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/chrome" --virtual-time-budget=10000 \
    --dump-dom "file://$1#selftest" 2>/dev/null | grep -o '<body[^>]*>'
}
small=(--runs 2 --episodes 60 --set physics.backend=grid --set experiment.final_window=20 --quiet)

"$cfq" run "$scenarios/house.yaml" "${small[@]}" --out "$work/run" > "$work/run.txt"
grep -q "$work/run/report.html" "$work/run.txt"
body=$(load "$work/run/report.html")
case "$body" in *'data-ready="5"'*'data-errors="0"'*) ;; *) echo "report: $body"; exit 1 ;; esac
dom=$("$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/chrome" --virtual-time-budget=10000 \
  --dump-dom "file://$work/run/report.html#selftest" 2>/dev/null)
players=$(grep -o 'class="player"[^>]*data-drawn="[1-9][0-9]*"' <<< "$dom" | wc -l)
[ "$players" -eq 5 ] || { echo "$players of 5 replays drawn"; exit 1; }
# The policies, macro-states and flows are shown at least 480 pixels wide (they were 90-pixel thumbnails).
narrowest=$(grep -o 'data-narrowest-figure="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
[ "${narrowest:-0}" -ge 480 ] || { echo "the narrowest figure is ${narrowest:-0} pixels wide"; exit 1; }
# The robot is drawn at least 5 pixels across on the screen, whatever the floor's size.
small_robot=$(grep -o 'data-robot-pixels="[0-9.]*"' <<< "$dom" | grep -o '[0-9.]*' | awk '$1 < 5' | wc -l)
[ "$small_robot" -eq 0 ] || { echo "$small_robot replays draw the robot under 5 pixels"; exit 1; }
# One row is the winner's, the main job's learners stand against its planner, and only the learners with
# macro-states have a macro-state figure.
[ "$(grep -o '<tr class="winner">' "$work/run/report.html" | wc -l)" -eq 1 ]
grep -q 'x planner-ground</td>' "$work/run/report.html"
[ -e "$work/run/figures/macro-cfq-16.png" ] && [ ! -e "$work/run/figures/macro-q-100x100.png" ] &&
  [ ! -e "$work/run/figures/macro-planner-ground.png" ]
"$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/chrome" --hide-scrollbars \
  --window-size=1200,1800 --virtual-time-budget=10000 --screenshot="$work/report.png" \
  "file://$work/run/report.html#selftest" > /dev/null 2>&1
[ "$(stat -c %s "$work/report.png")" -gt 20000 ]
echo "the report loads in Chromium without script errors, its 5 replays drawn, the winner marked; screenshot $work/report.png"

# On a 60 m floor the robot's true size is under 5 pixels: drawn at 5.
"$cfq" run "$scenarios/maps/depot.yaml" --runs 1 --episodes 4 --set physics.backend=grid --set experiment.block=2 \
  --set experiment.final_window=2 --quiet --force --out "$work/depot" > /dev/null
depot=$("$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/chrome" --virtual-time-budget=10000 \
  --dump-dom "file://$work/depot/report.html#selftest" 2>/dev/null | grep -o 'data-robot-pixels="[0-9.]*"' | sort -u)
[ "$depot" = 'data-robot-pixels="5.0"' ] || { echo "depot's robot: $depot"; exit 1; }
echo "the robot is drawn 5 pixels across on a large floor"

rm "$work/run/report.html"
"$cfq" report "$work/run" --out "$work/again.html" > /dev/null
[ -s "$work/again.html" ] && [ ! -e "$work/run/report.html" ]
set +e
"$cfq" report "$work" 2> "$work/not-a-run.txt"
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "no summary.json here" "$work/not-a-run.txt"

"$cfq" compare "$scenarios/slippery/normal.yaml" "$scenarios/slippery/oil.yaml" --runs 1 --episodes 4 --quiet \
  --set physics.backend=grid \
  --set experiment.block=2 --set experiment.final_window=2 --set experiment.max_steps=3000 \
  --out "$work/compare" > /dev/null
body=$(load "$work/compare/report.html")
case "$body" in *'data-errors="0"'*) ;; *) echo "compare report: $body"; exit 1 ;; esac
[ -s "$work/compare/oil/report.html" ]
echo "cfq report rewrites the page; cfq compare's page and each ground's load too"

"$cfq" replay "$work/run" cfq-16 --episodes 2 --fps 5 --seconds 2 --out "$work/replay.gif" > /dev/null
frames=$(/usr/bin/python3 -c "from PIL import Image; print(Image.open('$work/replay.gif').n_frames)")
[ "$frames" -eq 20 ] || { echo "replay.gif has $frames frames, not 2 x 5 x 2"; exit 1; }
"$cfq" replay "$work/run" cfq-16 --fps 5 --seconds 2 --out "$work/replay.mp4" > /dev/null
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
  "$work/replay.mp4")
[ "$frames" -eq 10 ] || { echo "replay.mp4 has $frames frames, not 10"; exit 1; }
# --episodes counts traced greedy episodes; asked for more, it says how many there were.
"$cfq" replay "$work/run" cfq-16 --episodes 9 --fps 2 --seconds 1 --out "$work/nine.gif" | grep -q "the run traced 5 greedy episodes"
echo "cfq replay wrote a GIF of 20 frames and an MP4 of 10"

# A simulated episode becomes the same replay: 1 episode x 10 frames per second x 8 s.
"$cfq" simulate "$scenarios/house.yaml" --set physics.backend=grid --set experiment.max_steps=200 --policy random \
  --episodes 1 --trace "$work/sim.csv" --replay "$work/sim.gif" > /dev/null
frames=$(/usr/bin/python3 -c "from PIL import Image; print(Image.open('$work/sim.gif').n_frames)")
[ "$frames" -eq 80 ] || { echo "sim.gif has $frames frames, not 80"; exit 1; }
echo "cfq simulate --replay wrote a GIF of 80 frames"

# A differential drive: its trace has theta, and the report's replays and cfq replay draw the heading.
"$cfq" run "$scenarios/turtlebot3/house-burger.yaml" --runs 1 --episodes 20 --set experiment.final_window=10 \
  --set experiment.block=10 --quiet --no-plots --out "$work/burger" > /dev/null
head -1 "$work/burger/traces/cfq.csv" | grep -q ',theta$'
body=$(load "$work/burger/report.html")
case "$body" in *'data-ready="3"'*'data-errors="0"'*) ;; *) echo "burger report: $body"; exit 1 ;; esac
grep -q '"h": \[' "$work/burger/report.html"
"$cfq" replay "$work/burger" cfq --fps 5 --seconds 1 --out "$work/burger.gif" > /dev/null
frames=$(/usr/bin/python3 -c "from PIL import Image; print(Image.open('$work/burger.gif').n_frames)")
[ "$frames" -eq 5 ] || { echo "burger.gif has $frames frames, not 5"; exit 1; }
echo "a differential drive's report (3 replays with headings) and replay load and draw"
