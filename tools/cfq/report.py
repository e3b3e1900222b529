#!/usr/bin/env python3
"""One self-contained HTML page of a cfq output directory (cfq run and cfq compare write it; cfq report calls
this script):

    report.py OUT [--out FILE] [--draw] [--quiet]                 OUT/report.html (or FILE)
    report.py --compare DIR OUT_A OUT_B ... [--draw] [--quiet]    DIR/report.html: the grounds side by side,
                                                                  linking each ground's own OUT/report.html
                                                                  (written too)

--draw draws every figure first, as plot.py does (cfq run and cfq compare: one Python for both, each map file
read once).

The page holds the scenario (walls, patches, goal, starts), the summary table (steps, time, return, the share
that reached the goal, collisions, against the optimum or the best planner), the learning curves with their
bands and the step cap, each variant's policy, macro-states and flow, the sweep's table, and for each variant
an animated replay of its first run's greedy episodes (the robot's disc over the map: play, pause, scrub,
speed, episode). No network: the figures are inline PNG, the replay a canvas and a small inline script.
Needs matplotlib (Debian: python3-matplotlib); the figures missing from OUT/figures are drawn first.
"""

import base64
import csv
import html
import io
import math
import json
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results  # noqa: E402

plt = results.pyplot("report.py")
import numpy as np  # noqa: E402  (after the re-run with Debian's Python, which has it)

# A replay holds at most this many points per episode (a 20,000-decision episode at the step cap is thinned
# evenly, its last point kept): the page stays a few MB whatever the run.
MAX_REPLAY_POINTS = 4000
START = (31, 78, 156)  # the tint of the start cells on the scenario's map
# Who chose a decision (the agent's decision_mode in the trace), as the replay colours the disc.
MODE_COLOURS = {"flow": "#7d3c98", "guard": "#2471a3"}
MODE_NAMES = {"choose": "the policy", "macro": "the policy", "": "the policy", "flow": "the compulsory flow pi_TF",
              "guard": "the guard"}

STYLE = """
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1100px; padding: 0 20px 60px;
       color: #1d2330; }
h1 { margin: 24px 0 4px; } h2 { margin-top: 36px; border-bottom: 1px solid #d5d9e0; padding-bottom: 4px; }
nav a { margin-right: 14px; } .facts { color: #566; }
.wide { overflow-x: auto; }
table { border-collapse: collapse; margin: 10px 0; font-variant-numeric: tabular-nums; font-size: 14px; }
th, td { padding: 4px 8px; border-bottom: 1px solid #e3e6eb; text-align: right; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; } th { background: #f3f5f8; }
td.short { color: #b03a2e; font-weight: 600; }
tr.winner td { background: #eaf6ec; } .badge { background: #2e7d32; color: #fff; border-radius: 4px;
  padding: 0 5px; margin-left: 6px; font-size: 12px; } .verdict { font-size: 16px; }
img { max-width: 100%; height: auto; } figure { margin: 12px 0; } figcaption { color: #566; font-size: 13px; }
.variant figure img { width: auto; max-width: 100%; }  /* one figure a row, at its own size: its legend legible */
.player { border: 1px solid #d5d9e0; border-radius: 6px; padding: 10px; margin: 14px 0; }
.player canvas { display: block; border: 1px solid #ccc; image-rendering: pixelated; max-width: 100%; }
.controls { display: flex; gap: 10px; align-items: center; margin-top: 8px; flex-wrap: wrap; }
.controls input[type=range] { flex: 1; min-width: 200px; } .clock { color: #344; font-size: 13px; }
.legend span { display: inline-block; width: 11px; height: 11px; border-radius: 50%; margin: 0 4px 0 10px; }
"""

SCRIPT = r"""
"use strict";
(function () {
  const body = document.body;
  window.addEventListener("error", function (e) {
    body.dataset.errors = String(Number(body.dataset.errors || 0) + 1);
    body.dataset.lastError = String(e.message);
  });
  const data = JSON.parse(document.getElementById("replay-data").textContent);

  function Player(root, v, floor) {
    const canvas = root.querySelector("canvas"), ctx = canvas.getContext("2d");
    const play = root.querySelector(".play"), scrub = root.querySelector(".scrub");
    const choice = root.querySelector(".episode"), speed = root.querySelector(".speed");
    const clock = root.querySelector(".clock");
    const [xmin, ymin, xmax, ymax] = floor.bounds;
    const image = new Image();
    let e = 0, t = 0, playing = false, last = null, loaded = false;
    const episode = () => v.episodes[e];
    const duration = () => { const ts = episode().t; return Math.max(ts[ts.length - 1], 1e-9); };
    // Simulated time per second of replay: an episode lasts about 12 s at speed 1.
    const rate = () => duration() / 12 * Number(speed.value);
    const pixel = (x, y) => [(x - xmin) / (xmax - xmin) * canvas.width, (ymax - y) / (ymax - ymin) * canvas.height];
    function index(time) {  // the last decision at or before `time`
      const ts = episode().t;
      let lo = 0, hi = ts.length - 1;
      if (time >= ts[hi]) return hi;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= time) lo = mid; else hi = mid; }
      return lo;
    }
    function position(i, time) {
      const E = episode();
      if (i + 1 >= E.t.length) return [E.x[i], E.y[i]];
      const span = E.t[i + 1] - E.t[i], w = span > 0 ? Math.min(1, (time - E.t[i]) / span) : 0;
      return [E.x[i] + w * (E.x[i + 1] - E.x[i]), E.y[i] + w * (E.y[i + 1] - E.y[i])];
    }
    function draw() {
      const E = episode(), i = index(t), here = position(i, t);
      ctx.imageSmoothingEnabled = false;
      ctx.fillStyle = "#ffffff";
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      if (loaded) ctx.drawImage(image, 0, 0, canvas.width, canvas.height);
      ctx.strokeStyle = data.colours.path;
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let k = 0; k <= i; ++k) { const p = pixel(E.x[k], E.y[k]); if (k) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]); }
      const p = pixel(here[0], here[1]);
      ctx.lineTo(p[0], p[1]);
      ctx.stroke();
      // The robot at its size, but never under 5 pixels on the screen (a TurtleBot on a 60 m floor is 2).
      const shown = canvas.width / Math.max(canvas.clientWidth || canvas.width, 1);
      const radius = Math.max(5 * shown, v.radius / (xmax - xmin) * canvas.width);
      root.dataset.robotPixels = (radius / shown).toFixed(1);
      ctx.beginPath();
      ctx.arc(p[0], p[1], radius, 0, 2 * Math.PI);
      ctx.fillStyle = data.colours.modes[v.modes[E.m[i]]] || data.colours.robot;
      ctx.fill();
      ctx.strokeStyle = "#ffffff";
      ctx.lineWidth = 1.5;
      ctx.stroke();
      if (E.h) {  // a differential drive's heading: a line from the centre to the rim
        ctx.beginPath();
        ctx.moveTo(p[0], p[1]);
        ctx.lineTo(p[0] + radius * Math.cos(E.h[i]), p[1] - radius * Math.sin(E.h[i]));
        ctx.stroke();
      }
      const end = E.reached ? "reached the goal" : "stopped at the step cap";
      const decision = Math.min(E.k[i] + 1, E.decisions);  // the decisions kept when a long one was thinned
      clock.textContent = "t = " + t.toFixed(1) + " of " + duration().toFixed(1) + " " + v.unit + ", decision " +
          decision + " of " + E.decisions + " (" + end + ")";
      scrub.value = String(Math.round(1000 * t / duration()));
      root.dataset.drawn = String(decision);
      root.dataset.episode = String(e);
    }
    function tick(now) {
      if (!playing) return;
      if (last !== null) t = Math.min(duration(), t + (now - last) / 1000 * rate());
      last = now;
      draw();
      if (t >= duration()) { playing = false; play.textContent = "Play"; return; }
      requestAnimationFrame(tick);
    }
    play.addEventListener("click", function () {
      playing = !playing;
      play.textContent = playing ? "Pause" : "Play";
      if (playing) { if (t >= duration()) t = 0; last = null; requestAnimationFrame(tick); }
    });
    scrub.addEventListener("input", function () { t = Number(scrub.value) / 1000 * duration(); draw(); });
    choice.addEventListener("change", function () { e = Number(choice.value); t = 0; draw(); });
    this.seek = function (fraction) { t = fraction * duration(); draw(); };
    this.ready = new Promise(function (resolve) {
      image.onload = function () { loaded = true; draw(); resolve(); };
      image.onerror = function () { draw(); resolve(); };
    });
    image.src = floor.image;
    draw();
  }

  const players = [];
  document.querySelectorAll(".player").forEach(function (root) {
    const v = data.variants[Number(root.dataset.index)];
    players.push(new Player(root, v, data.floors[v.floor]));
  });
  window.cfqReport = { players: players };
  // Ready once every map is drawn; the browser test (#selftest) also moves every replay to its end, and
  // #seek=F to the fraction F of its episode (the screenshots of docs/results.md).
  const figures = Array.from(document.querySelectorAll("#variants img"));
  const shown = figures.map(function (i) {
    return i.complete ? Promise.resolve() : new Promise(function (done) { i.onload = done; i.onerror = done; });
  });
  Promise.all(players.map(function (p) { return p.ready; }).concat(shown)).then(function () {
    const asked = /seek=([0-9.]+)/.exec(location.hash);
    const fraction = location.hash === "#selftest" ? 1 : asked ? Number(asked[1]) : null;
    if (fraction !== null) players.forEach(function (p) { p.seek(fraction); });
    // #show=ID shows that section alone (the screenshots of docs/results.md, tools/dev/results_figures.sh).
    const shown_section = /show=([a-z]+)/.exec(location.hash);
    if (shown_section && document.getElementById(shown_section[1])) {
      document.querySelectorAll("section").forEach(function (s) {
        if (s.id !== shown_section[1]) s.style.display = "none";
      });
    }
    // The narrowest figure of the variants' section as shown, for the browser test (legible, not a thumbnail).
    const widths = figures.map(function (i) { return i.clientWidth; });
    body.dataset.narrowestFigure = String(widths.length ? Math.min.apply(null, widths) : 0);
    body.dataset.ready = String(players.length);
  });
})();
"""


def png_uri(data):
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def figure_uri(path):
    if not os.path.isfile(path):
        return None
    with open(path, "rb") as f:
        return png_uri(f.read())


def image_uri(array):
    buffer = io.BytesIO()
    plt.imsave(buffer, array, format="png")
    return png_uri(buffer.getvalue())


def esc(text):
    return html.escape(str(text), quote=True)


def mean_text(final, key, digits):
    if key not in final:
        return "-"
    mean, error = final[key], final.get(key + "_stderr", 0.0)
    return f"{mean:,.{digits}f} &plusmn; {error:,.{digits}f}"


def against_text(variant):
    """summary.json's "against" (experiment/standing): final steps over the optimum or Best-Q, or the time to the
    goal (steps on the grid world) over the fastest planner's."""
    against = variant.get("against")
    if not against:
        return "-"
    return f"{against['ratio']:.2f} x {esc(against['reference'])}"


def greedy_text(variant, continuous):
    """The greedy episodes after learning (experiment.evaluation), as cfq run's table gives them."""
    evaluation = variant.get("evaluation")
    if not evaluation:
        return "-"
    key, digits, unit = ("mean_time_s", 2, " s") if continuous else ("mean_steps", 1, "")
    return f"{mean_text(evaluation, key, digits)}{unit}, {reached_text(evaluation.get('success'))}"


def reached_text(reached):
    """A share as cfq prints it: 100 % only when it is all, else to 0.1 %, rounded down."""
    if reached is None:
        return "-"
    return "100 %" if reached >= 1 else f"{math.floor(1000 * max(reached, 0.0)) / 10:.1f} %"


def share_cell(final, key):
    value = final.get(key)
    short = value is not None and value < 1
    return f"<td class=\"{'short' if short else ''}\">{reached_text(value)}</td>"


def summary_section(summary):
    variants = summary["variants"]
    continuous = any(results.continuous_time(v) for v in variants)
    weighted = "sct" if continuous else "spl"
    evaluated = any(v.get("evaluation") for v in variants)
    winner = summary.get("winner", {}).get("variant")
    rows = []
    for v in variants:
        final = v["final"]
        on_macro = results.on_macro_states(v)
        time_cell = f"<td>{mean_text(final, 'mean_time_s', 2)}</td>" if continuous else ""
        greedy_cell = f"<td>{greedy_text(v, continuous)}</td>" if evaluated else ""
        won = v["name"] == winner
        name = esc(v["name"]) + (" <span class=\"badge\">winner</span>" if won else "")
        rows.append(
            f"<tr class=\"{'winner' if won else ''}\"><td>{name}</td><td>{esc(v['algorithm'])}</td>"
            f"<td>{v['macro_states'] if on_macro else '-'}</td>"
            f"<td>{mean_text(final, 'mean_steps', 1)}</td>{time_cell}<td>{against_text(v)}</td>"
            f"{share_cell(final, 'reached_goal')}{share_cell(final, 'success')}"
            f"<td>{mean_text(final, 'contacts', 2)}</td><td>{mean_text(final, weighted, 3)}</td>"
            f"<td>{reached_text(final.get('stuck'))}</td>{greedy_cell}"
            f"<td>{mean_text(final, 'mean_return', 1)}</td></tr>")
    # The final window is the whole run when the run is shorter (the runner's own rule): say what was averaged.
    window = min(variants[0]["final_window"], variants[0]["episodes"]) if variants else 0
    time_head = "<th>time to goal (s)</th>" if continuous else ""
    greedy_head = "<th>greedy after learning</th>" if evaluated else ""
    winner_part = (f"<p class=\"verdict\">Winner: <strong>{esc(winner)}</strong> "
                   f"({esc(summary['winner'].get('rule', ''))}).</p>" if winner else "")
    return (
        f"<section id=\"summary\"><h2>Summary</h2>{winner_part}<p>Means over runs of each run's last {window} "
        "episodes, &plusmn; one standard error over runs. <em>M</em> is the macro-states a learner's tables are over "
        "(- for learners on the lattice's cells), <em>reached</em> the share of the final episodes that reached "
        "the goal (the others stopped at the step cap; red below 100 %), <em>success</em> the share that "
        "reached it without any contact, as the navigation benchmarks count it (BARN, arena-rosnav), "
        "<em>contacts</em> the contacts with walls per episode, "
        + ("<em>SCT</em> success weighted by completion time against each start's reference time "
           "(Yokoyama et al. 2021)" if continuous else
           "<em>SPL</em> success weighted by path length against each start's shortest path "
           "(Anderson et al. 2018)")
        + ", <em>stuck</em> the share that made no progress for the stuck time (docs/results.md), "
        "<em>against</em> the final steps over the exact optimum (or Best-Q), or the time to goal over the "
        "fastest planner's"
        + (", <em>greedy after learning</em> the learnt policy's own episodes after the run (experiment."
           "evaluation): time or steps, and success" if evaluated else "")
        + ".</p>"
        "<div class=\"wide\"><table><tr><th>variant</th><th>learner</th><th>M</th>"
        f"<th>steps</th>{time_head}<th>against</th><th>reached</th><th>success</th><th>contacts</th>"
        f"<th>{weighted.upper()}</th><th>stuck</th>{greedy_head}<th>return</th></tr>{''.join(rows)}</table></div>"
        f"{incidents_part(variants)}</section>")


def incidents_part(variants):
    """The episodes that ended at the step cap or stuck, as summary.json lists the latest of each run."""
    rows = []
    for v in variants:
        for i in v.get("incidents", []):
            where = "-"
            if i.get("stuck") and "stuck_position" in i:
                x, y = i["stuck_position"]
                where = f"({x:.2f}, {y:.2f}) at {i['stuck_at']:.1f}, under {esc(i.get('stuck_mode') or '-')}"
            kind = " and ".join(k for k, on in (("at the cap", i.get("truncated")), ("stuck", i.get("stuck"))) if on)
            rows.append(f"<tr><td>{esc(v['name'])}</td><td>{i['run']}</td><td>{esc(i['phase'])}</td>"
                        f"<td>{i['episode']}</td><td>{esc(kind)}</td><td>{i['steps']}</td>"
                        f"<td>{i.get('contacts', 0)}</td><td>{where}</td></tr>")
    if not rows:
        return "<p>No episode ended at the step cap or was stuck.</p>"
    return ("<h3>Episodes that ended badly</h3><p>The latest of each run at the step cap or stuck (no progress "
            "towards the goal for the stuck time): where it was first stuck and who chose then. Their last "
            "decisions are in incidents.csv.</p>"
            f"<details><summary>{len(rows):,} episode{'s' if len(rows) != 1 else ''} (show the table)</summary>"
            "<div class=\"wide\"><table><tr><th>variant</th><th>run</th>"
            "<th>phase</th><th>episode</th><th>how</th><th>decisions</th><th>contacts</th>"
            f"<th>stuck where</th></tr>{''.join(rows[:200])}</table></div></details>")


def scenario_section(floor, name):
    if floor is None:
        return ""
    picture = results.load_picture()
    k = picture.pixels_per_cell(floor.description)
    image = picture.floor(floor.description, floor.cells, k).astype(float)
    d = floor.description
    start = floor.start.reshape(d["rows"], d["cols"])[::-1].repeat(k, axis=0).repeat(k, axis=1)
    image[start] = 0.75 * image[start] + 0.25 * np.array(START)  # the start cells tinted
    image = image.astype(np.uint8)
    xmin, ymin, xmax, ymax = floor.bounds
    width = 7.0
    height = max(2.5, min(9.0, width * (ymax - ymin) / (xmax - xmin)))
    fig, ax = plt.subplots(figsize=(width + 2.6, height))
    ax.imshow(image, extent=(xmin, xmax, ymin, ymax), interpolation="nearest")
    from matplotlib.patches import Patch
    rgb = [tuple(c / 255 for c in colour) for colour in (picture.WALL, picture.GOAL, picture.CUT_OFF)]
    handles = [Patch(facecolor=rgb[0], label="wall, unknown"), Patch(facecolor=rgb[1], label="goal"),
               Patch(facecolor=rgb[2], label="cut off from the goal")]
    handles += [Patch(facecolor=tuple(c / 255 for c in picture.PATCHES[i % len(picture.PATCHES)]), label=patch)
                for i, patch in enumerate(floor.patch_names)]
    if floor.starts:
        handles.append(Patch(facecolor=tuple(c / 255 for c in START), alpha=0.4,
                             label=f"start cells ({len(floor.starts):,}), tinted"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: {d['cols']} x {d['rows']} cells, {int((floor.cells['wall'] == 0).sum()):,} free")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100, bbox_inches="tight")
    plt.close(fig)
    return (f"<section id=\"scenario\"><h2>Scenario</h2><figure><img alt=\"the scenario's map\" "
            f"src=\"{png_uri(buffer.getvalue())}\"><figcaption>The lattice as cfq sees it: walls and unknown "
            "space, ground patches by name, the goal, the start cells.</figcaption></figure></section>")


def curves_section(out):
    uri = figure_uri(os.path.join(out, "figures", "curves.png"))
    if uri is None:
        return ""
    return ("<section id=\"curves\"><h2>Learning curves</h2><figure><img alt=\"learning curves\" "
            f"src=\"{uri}\"><figcaption>Mean steps per episode over blocks of episodes, a band of one standard "
            "error over runs, references dashed, the step cap drawn; below, the share of episodes that reached "
            "the goal.</figcaption></figure></section>")


def thinned(episode):
    n = len(episode["t"])
    if n <= MAX_REPLAY_POINTS:
        keep = list(range(n))
    else:
        step = (n - 1) / (MAX_REPLAY_POINTS - 1)
        keep = sorted({round(i * step) for i in range(MAX_REPLAY_POINTS)} | {n - 1})
    return keep


def replay_data(out, summary, floors):
    """The replays' JSON: per variant its greedy episodes, thinned, and an index into the floor pictures (one
    per distinct map, shared by the variants on it). Returns (variants, pictures)."""
    picture = results.load_picture()
    variants = []
    images = {}
    pictures = []
    for index, v in enumerate(summary["variants"]):
        episodes = results.read_episodes(out, v["name"], v)
        floor = floors.get(v["name"])
        if not episodes or floor is None:
            continue
        key = (floor.bounds, floor.cells["wall"].tobytes(), floor.cells["patch"].tobytes())
        if key not in images:
            images[key] = len(images)
            big = picture.floor(floor.description, floor.cells,
                                max(1, 720 // max(floor.description["cols"], floor.description["rows"])))
            pictures.append({"image": image_uri(big), "bounds": floor.bounds})
        modes = []
        entries = []
        for e in episodes:
            keep = thinned(e)
            marks = []
            chooser = [m if m != "end" else (e["mode"][i - 1] if i else "") for i, m in enumerate(e["mode"])]
            for i in keep:  # the end row (where the last decision led) keeps the last decision's chooser
                if chooser[i] not in modes:
                    modes.append(chooser[i])
                marks.append(modes.index(chooser[i]))
            decisions = len(e["t"]) - (1 if e["mode"] and e["mode"][-1] == "end" else 0)
            entries.append({"t": [round(e["t"][i], 4) for i in keep], "x": [round(e["x"][i], 4) for i in keep],
                            "y": [round(e["y"][i], 4) for i in keep], "k": keep, "m": marks,
                            "reached": e["reached"], "decisions": decisions})
            if e.get("theta") is not None:  # a differential drive: its heading at each kept decision
                entries[-1]["h"] = [round(e["theta"][i], 4) for i in keep]
        variants.append({"index": index, "name": v["name"], "floor": images[key], "radius": v.get("robot_radius", 0.15),
                         "unit": "s" if results.continuous_time(v) else "steps", "modes": modes, "episodes": entries})
    return variants, pictures


def replay_section(variants, pictures):
    if not variants:
        return ""
    parts = ["<section id=\"replays\"><h2>Replays</h2><p>The greedy episodes of each variant's first run after "
             "learning, as the trace records them (traces/VARIANT.csv): the robot's disc between its decisions, "
             "its path behind it. Play, drag the slider, choose an episode and a speed.</p>"]
    for i, v in enumerate(variants):
        options = "".join(
            f"<option value=\"{k}\">episode {k + 1}: {e['decisions']:,} decisions, "
            f"{'goal' if e['reached'] else 'step cap'}</option>" for k, e in enumerate(v["episodes"]))
        legend = ""
        shown = sorted({MODE_NAMES.get(m, m) for m in v["modes"]} - {"the policy"})
        if shown:
            colours = {MODE_NAMES.get(m, m): MODE_COLOURS.get(m) for m in v["modes"]}
            legend = ("<div class=\"legend\">disc colour, who chose the decision:<span style=\"background:#d22828\">"
                      "</span>the policy" + "".join(
                          f"<span style=\"background:{colours[name]}\"></span>{esc(name)}" for name in shown
                          if colours.get(name)) + "</div>")
        floor = pictures[v["floor"]]
        xmin, ymin, xmax, ymax = floor["bounds"]
        width = 640
        height = round(width * (ymax - ymin) / (xmax - xmin))
        if height > 640:
            width, height = round(640 * (xmax - xmin) / (ymax - ymin)), 640
        parts.append(
            f"<div class=\"player\" data-index=\"{i}\" data-variant=\"{esc(v['name'])}\"><h3>{esc(v['name'])}</h3>"
            f"<canvas width=\"{width}\" height=\"{height}\"></canvas><div class=\"controls\">"
            "<button class=\"play\" type=\"button\">Play</button>"
            "<input class=\"scrub\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\" aria-label=\"time\">"
            f"<select class=\"episode\" aria-label=\"episode\">{options}</select>"
            "<select class=\"speed\" aria-label=\"speed\"><option value=\"0.25\">x 0.25</option>"
            "<option value=\"0.5\">x 0.5</option><option value=\"1\" selected>x 1</option>"
            "<option value=\"2\">x 2</option><option value=\"4\">x 4</option></select></div>"
            f"<div class=\"clock\"></div>{legend}</div>")
    parts.append("</section>")
    return "".join(parts)


def variant_figures_section(out, summary):
    parts = []
    for v in summary["variants"]:
        name = results.file_name(v["name"])
        figures = []
        for prefix, caption in (("policy", "greedy policy and greedy episodes"), ("macro", "macro-states"),
                                ("flow", "the compulsory flow: mean N_TF and R_TF")):
            uri = figure_uri(os.path.join(out, "figures", f"{prefix}-{name}.png"))
            if uri:
                figures.append(f"<figure><img alt=\"{esc(v['name'])}: {caption}\" src=\"{uri}\">"
                               f"<figcaption>{esc(caption)}</figcaption></figure>")
        if figures:
            parts.append(f"<h3>{esc(v['name'])}</h3><div class=\"variant\">{''.join(figures)}</div>")
    if not parts:
        return ""
    return "<section id=\"variants\"><h2>Policies, macro-states and flows</h2>" + "".join(parts) + "</section>"


def csv_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return ""
    head = "".join(f"<th>{esc(h)}</th>" for h in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>" for row in rows[1:])
    return f"<table><tr>{head}</tr>{body}</table>"


def sweep_section(out):
    path = os.path.join(out, "sweep.csv")
    if not os.path.isfile(path):
        return ""
    uri = figure_uri(os.path.join(out, "figures", "sweep.png"))
    figure = f"<figure><img alt=\"the sweep\" src=\"{uri}\"></figure>" if uri else ""
    return f"<section id=\"sweep\"><h2>Sweep</h2>{csv_table(path)}{figure}</section>"


def page(title, facts, sections, replays=(), pictures=()):
    nav = "".join(f"<a href=\"#{anchor}\">{label}</a>" for anchor, label in
                  (("summary", "Summary"), ("scenario", "Scenario"), ("curves", "Curves"), ("replays", "Replays"),
                   ("variants", "Policies"), ("sweep", "Sweep"), ("compare", "Grounds"))
                  if f"id=\"{anchor}\"" in "".join(sections))
    data = json.dumps({"variants": list(replays), "floors": list(pictures),
                       "colours": {"robot": "#d22828", "path": "#f0962a", "modes": MODE_COLOURS}},
                      separators=(",", ":")).replace("</", "<\\/")
    return ("<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>{esc(title)}</title>"
            f"<style>{STYLE}</style></head><body data-ready=\"0\" data-errors=\"0\"><h1>{esc(title)}</h1>"
            f"<p class=\"facts\">{facts}</p><nav>{nav}</nav>{''.join(sections)}"
            f"<script type=\"application/json\" id=\"replay-data\">{data}</script><script>{SCRIPT}</script>"
            "</body></html>")


def write_atomically(path, text):
    def write(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
    results.write_output(path, write)


def ensure_figures(out, maps=None):
    """The figures of plot.py, drawn first when they are not all there (figures/index.txt, which plot.py writes
    last, is missing): a run made with --no-plots, or one whose disk filled while drawing."""
    if os.path.isfile(os.path.join(out, "figures", "index.txt")):
        return
    import plot
    plot.draw_output(out, [], maps)


def run_report(out, target, maps=None):
    if not os.path.isfile(os.path.join(out, "summary.json")):
        live = results.live_summary(out)
        if live is not None:
            return write_live_report(out, target, live)
    summary = results.read_summary(out)
    # What the page takes from summary.json beyond read_summary's checks: a value of another type or a key
    # another version named otherwise is one line naming the file (docs/reliability.md, the fourth probe).
    with results.reading(os.path.join(out, "summary.json")):
        return write_report(out, target, summary, maps)


def write_live_report(out, target, live):
    """The page of a run under way or stopped: its curves so far (curves.live.csv), redrawn on each call."""
    import plot
    written = []
    plot.plot_curves(out, live, written, "curves-so-far")
    uri = figure_uri(written[0]) if written else None
    figure = f"<figure><img alt=\"learning curves so far\" src=\"{uri}\"></figure>" if uri else ""
    rows = "".join(
        f"<tr><td>{esc(v['name'])}</td><td>{v['runs']}</td><td>{v['curve'][-1]['block_end_episode']:,} "
        f"({v['curve'][-1]['runs']} run{'s' if v['curve'][-1]['runs'] != 1 else ''})</td>"
        f"<td>{mean_text(v['curve'][-1], 'mean_steps', 1)}</td>"
        f"<td>{reached_text(v['curve'][-1].get('success'))}</td></tr>" for v in live["variants"] if v["curve"])
    section = ("<section id=\"curves\"><h2>Curves so far</h2><p>The run is under way, or was stopped "
               "(<code>--resume</code> continues it): its blocks done so far, from curves.live.csv. The summary, "
               "replays and figures come when it ends.</p><div class=\"wide\"><table><tr><th>variant</th>"
               "<th>runs begun</th><th>latest block to episode</th><th>steps</th>"
               f"<th>success</th></tr>{rows}</table></div>{figure}</section>")
    write_atomically(target, page(f"cfq: {results.scenario_name(out)} (under way)",
                                  f"The curves so far. From {esc(os.path.abspath(out))}.", [section]))
    return target


def wall_time_text(timing, runs):
    """The last session's wall time, and, after --resume, that the runs done before it are not in it (they keep
    no time of their own)."""
    text = f"{timing.get('wall_seconds', 0):,.1f} s of wall time"
    resumed = timing.get("runs_resumed", 0)
    if resumed:
        text += (f" in the last session; {resumed} of the {runs} runs {'was' if resumed == 1 else 'were'} done "
                 f"before it (--resume), {'its' if resumed == 1 else 'their'} time not counted")
    return text


def write_report(out, target, summary, maps=None):
    maps = maps or results.Maps()
    ensure_figures(out, maps)
    floors = {}
    for v in summary["variants"]:
        floor = results.read_floor(out, v["name"], v.get("robot_radius", 0.15), v.get("lattice_cells"), maps)
        if floor is not None:
            floors[v["name"]] = floor
    name = results.scenario_name(out)
    first = next(iter(floors.values()), None)
    replays, pictures = replay_data(out, summary, floors)
    timing = summary.get("timing", {})
    variants = summary["variants"]
    shapes = sorted({f"{v['runs']} runs x {v['episodes']:,} episodes" for v in variants})
    facts = (f"{len(variants)} variant{'s' if len(variants) != 1 else ''} on the "
             f"{', '.join(sorted({v['backend'] for v in variants}))} world, {', '.join(shapes)}; "
             f"{wall_time_text(timing, sum(v['runs'] for v in variants))}. "
             f"From {esc(os.path.abspath(out))}.")
    sections = [summary_section(summary), scenario_section(first, name), curves_section(out),
                replay_section(replays, pictures), variant_figures_section(out, summary), sweep_section(out)]
    write_atomically(target, page(f"cfq: {name}", facts, sections, replays, pictures))
    return target


def run_compare(dir_, outs, maps=None):
    written = [run_report(out, os.path.join(out, "report.html"), maps) for out in outs]
    links = "".join(f"<li><a href=\"{esc(os.path.relpath(path, dir_))}\">{esc(results.scenario_name(out))}</a></li>"
                    for out, path in zip(outs, written))
    table = csv_table(os.path.join(dir_, "compare.csv")) if os.path.isfile(os.path.join(dir_, "compare.csv")) else ""
    uri = figure_uri(os.path.join(dir_, "figures", "compare.png"))
    figure = f"<figure><img alt=\"the grounds compared\" src=\"{uri}\"></figure>" if uri else ""
    section = (f"<section id=\"compare\"><h2>Grounds</h2>{table}{figure}<p>Each ground's own report:</p>"
               f"<ul>{links}</ul></section>")
    target = os.path.join(dir_, "report.html")
    write_atomically(target, page("cfq compare: " + ", ".join(results.scenario_name(o) for o in outs),
                                  f"{len(outs)} grounds. From {esc(os.path.abspath(dir_))}.", [section]))
    return written + [target]


def draw_figures(outs, quiet, maps, compare_dir=None):
    """plot.py's figures of each output (and of the comparison), listed as plot.py lists them."""
    import plot
    written = []
    if compare_dir is not None:
        plot.plot_comparison(compare_dir, outs, written)
    for out in outs:
        plot.draw_output(out, written, maps)
    if not quiet:
        print("figures:")
    for path in written:
        print("  " + path)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    quiet = "--quiet" in argv
    target = None
    if "--out" in argv:
        at = argv.index("--out")
        if at + 1 >= len(argv):
            sys.exit(__doc__)
        target = argv[at + 1]
        args.remove(target)
    maps = results.Maps()
    if "--compare" in argv:
        if len(args) < 2:
            sys.exit(__doc__)
        if "--draw" in argv:
            draw_figures(args[1:], quiet, maps, args[0])
        written = run_compare(args[0], args[1:], maps)
    else:
        if len(args) != 1:
            sys.exit(__doc__)
        if "--draw" in argv:
            draw_figures(args, quiet, maps)
        written = [run_report(args[0], target or os.path.join(args[0], "report.html"), maps)]
    if not quiet:
        print("report:")
    for path in written:
        print("  " + path)


if __name__ == "__main__":
    results.run_script(main, "cfq report")
