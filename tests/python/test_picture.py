"""render() and the replays of cfq replay and the HTML report draw one picture: the floor read back from a
run's map file equals the environment's, pixel for pixel, and so does a frame with the robot on it."""

import importlib.util
import sys

import numpy as np

import cfq
from conftest import GRID, HOUSE, SOURCE


def tool(name):
    sys.path.insert(0, str(SOURCE / "tools" / "cfq"))
    spec = importlib.util.spec_from_file_location(name, SOURCE / "tools" / "cfq" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_runs_map_draws_the_picture_render_draws(tmp_path):
    overrides = {**GRID, "world.ground.patches": [{"name": "wet", "rect": [1, 1, 3, 2], "friction": 0.3}]}
    cfq.run(HOUSE, runs=1, episodes=5, overrides=overrides, out=tmp_path / "out")
    results = tool("results")
    summary = results.read_summary(tmp_path / "out")
    name = summary["variants"][0]["name"]
    floor = results.read_floor(tmp_path / "out", name, summary["variants"][0]["robot_radius"])
    env = cfq.make_env(HOUSE, overrides=overrides, render_mode="rgb_array")
    env.reset(seed=1)
    picture = results.load_picture()
    expected = picture.floor(env.description, env._cell_layers())
    assert floor.patch_names == ["wet"]
    assert np.array_equal(picture.floor(floor.description, floor.cells), expected)
    assert (expected == picture.PATCHES[0]).all(axis=2).sum() > 0  # the patch is drawn
    position = (2.05, 7.35)
    assert np.array_equal(picture.draw(floor.description, floor.cells, [(2.0, 7.0)], position),
                          picture.draw(env.description, env._cell_layers(), [(2.0, 7.0)], position))
    # render() is that picture with the robot where the environment has it
    assert np.array_equal(env.render(), picture.draw(env.description, env._cell_layers(), list(env._path),
                                                     env._position))


def test_replay_frames_follow_the_trace(tmp_path):
    cfq.run(HOUSE, runs=1, episodes=30, overrides=GRID, out=tmp_path / "out")
    results = tool("results")
    name = results.read_summary(tmp_path / "out")["variants"][0]["name"]
    episode = results.read_episodes(tmp_path / "out", name)[0]
    replay = tool("replay")
    times = replay.frames_of(episode, fps=10, seconds=3)
    assert len(times) == 30 and times[0] == 0 and times[-1] == episode["t"][-1]
    # between two decisions the robot is on the segment joining them
    t = 0.5 * (episode["t"][0] + episode["t"][1])
    x, y, i = results.position_at(episode, t)
    assert i == 0
    assert np.isclose(x, 0.5 * (episode["x"][0] + episode["x"][1]))
    assert np.isclose(y, 0.5 * (episode["y"][0] + episode["y"][1]))
