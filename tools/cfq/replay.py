#!/usr/bin/env python3
"""A replay of a variant's greedy episodes as a video file (cfq replay calls this script):

    replay.py OUT VARIANT [--out FILE.gif|FILE.mp4] [--episodes N] [--fps F] [--seconds S] [--quiet]

--out defaults to replay.gif, --episodes to 1 (at most 100), --fps to 10 (at most 60), --seconds to 8 (0.5 to
600).

OUT is an output directory of cfq run; the episodes are those of the variant's first run in
OUT/traces/VARIANT.csv (the report's replays). Each frame is the picture Python's render() draws
(python/cfq/picture.py: walls, patches, the goal, the robot's disc, its recent path), the robot between its
decisions at the frame's time. An episode lasts S seconds of video (default 8) whatever its length. GIF through
Pillow, MP4 through ffmpeg (Debian: python3-pil, ffmpeg), both by matplotlib's animation writers. Written to
FILE.tmp then renamed, so a failed replay leaves no half file.
"""

import logging
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results  # noqa: E402

# matplotlib logs ffmpeg's whole stderr as a warning before it raises; the one line cfq replay prints says it.
logging.getLogger("matplotlib.animation").setLevel(logging.ERROR)

plt = results.pyplot("replay.py")
from matplotlib import animation  # noqa: E402

PATH_LENGTH = 200  # the points of the path behind the robot, as render()'s default path_length


def frames_of(episode, fps, seconds):
    """The times of an episode's frames: `seconds` of video at `fps`, the last at its end."""
    end = episode["t"][-1]
    count = max(2, round(fps * seconds))
    return [end * i / (count - 1) for i in range(count)]


def picture_at(picture, floor, background, episode, t):
    x, y, i = results.position_at(episode, t)
    path = list(zip(episode["x"][max(0, i - PATH_LENGTH):i + 1], episode["y"][max(0, i - PATH_LENGTH):i + 1]))
    return picture.draw(floor.description, floor.cells, path, (x, y), background=background,
                        heading=results.heading_at(episode, t))


def writer_for(target, fps):
    if target.endswith(".gif"):
        return animation.PillowWriter(fps=fps)
    if target.endswith(".mp4"):
        if not animation.FFMpegWriter.isAvailable():
            raise results.InputError("writing .mp4 needs ffmpeg (Debian: apt-get install ffmpeg); .gif needs none")
        return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise results.InputError(f"--out {target}: the file must end in .gif or .mp4")


def write_replay(out, variant, target, episodes, fps, seconds):
    summary = results.read_summary(out)
    chosen = [v for v in summary["variants"] if v["name"] == variant]
    if not chosen:
        names = ", ".join(v["name"] for v in summary["variants"])
        raise results.InputError(f"{out}: no variant '{variant}' (there are: {names})")
    with results.reading(os.path.join(out, "summary.json")):
        return draw_replay(out, variant, chosen[0], target, episodes, fps, seconds)


def draw_replay(out, variant, chosen, target, episodes, fps, seconds):
    floor = results.read_floor(out, variant, chosen.get("robot_radius", 0.15), chosen.get("lattice_cells"))
    recorded = results.read_episodes(out, variant, chosen)
    if floor is None or not recorded:
        raise results.InputError(f"{out}: variant '{variant}' has no map and trace (maps/, traces/) to replay")
    writer = writer_for(target, fps)
    picture = results.load_picture()
    background = picture.floor(floor.description, floor.cells)
    height, width = background.shape[:2]
    scale = max(1, 480 // max(width, height))  # even sizes for the MP4 encoder, at least 480 pixels across
    dpi = 100
    fig = plt.figure(figsize=(2 * ((width * scale + 1) // 2) / dpi, 2 * ((height * scale + 1) // 2) / dpi), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    shown = ax.imshow(background, interpolation="nearest")
    label = ax.text(4, 4, "", color="black", fontsize=9, va="top", ha="left",
                    bbox={"facecolor": "white", "alpha": 0.7, "edgecolor": "none", "pad": 2})
    unit = "s" if results.continuous_time(chosen) else "steps"
    frames = 0

    def write(tmp):
        nonlocal frames
        try:
            with writer.saving(fig, tmp, dpi):
                for number, episode in enumerate(recorded[:episodes]):
                    end = "goal" if episode["reached"] else "step cap"
                    for t in frames_of(episode, fps, seconds):
                        shown.set_data(picture_at(picture, floor, background, episode, t))
                        label.set_text(f"{variant}, episode {number + 1}: t = {t:.1f} {unit} ({end})")
                        writer.grab_frame()
                        frames += 1
        except subprocess.CalledProcessError as e:
            # ffmpeg writes the file itself: a full disk or a missing folder ends it, its last line says why.
            said = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
            lines = [line.strip() for line in said.splitlines() if line.strip()]
            why = lines[-1][:200] if lines else f"exit {e.returncode}"
            raise results.OutputError(f"cannot write '{target}': ffmpeg failed: {why}") from None
        except BrokenPipeError:
            raise results.OutputError(f"cannot write '{target}': ffmpeg ended before the last frame") from None

    try:
        results.write_output(target, write)
    finally:
        plt.close(fig)
    return frames, min(episodes, len(recorded))


def main(argv):
    # The defaults and bounds of cfq replay's options live here alone (cfq replay forwards what it is given).
    options = {"--out": "replay.gif", "--episodes": "1", "--fps": "10", "--seconds": "8"}
    args = []
    i = 1
    while i < len(argv):
        if argv[i] in options:
            if i + 1 >= len(argv):
                sys.exit(__doc__)
            options[argv[i]] = argv[i + 1]
            i += 2
            continue
        if argv[i] != "--quiet":
            args.append(argv[i])
        i += 1
    if len(args) != 2:
        sys.exit(__doc__)
    try:
        episodes, fps, seconds = int(options["--episodes"]), int(options["--fps"]), float(options["--seconds"])
    except ValueError:
        raise results.InputError("--episodes and --fps take integers, --seconds a number")
    if not (1 <= episodes <= 100 and 1 <= fps <= 60 and 0.5 <= seconds <= 600):
        raise results.InputError("--episodes must be in [1, 100], --fps in [1, 60], --seconds in [0.5, 600]")
    frames, replayed = write_replay(args[0], args[1], options["--out"], episodes, fps, seconds)
    if "--quiet" not in argv:
        # --episodes counts the greedy episodes the run traced, not its learning episodes (cfq run --episodes).
        asked = f" (--episodes {episodes}: the run traced {replayed} greedy episodes)" if replayed < episodes else ""
        print(f"wrote {options['--out']}: {replayed} episode{'s' if replayed != 1 else ''}, {frames} frames at "
              f"{fps} per second{asked}")


if __name__ == "__main__":
    results.run_script(main, "cfq replay")
