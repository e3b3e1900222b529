"""The environment follows Gymnasium's API: types, dtypes, spaces, seeding, termination vs truncation,
render, and bad input as ValueError with the CLI's located message."""

import numpy as np
import pytest

import cfq
from conftest import GRID, HOUSE


@pytest.mark.parametrize("backend", ["box2d", "grid"])
def test_reset_and_step_types(backend):
    env = cfq.make_env(HOUSE, overrides={"physics.backend": backend})
    obs, info = env.reset(seed=1)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == (4,)
    assert env.observation_space.contains(obs)
    assert set(info) >= {"cell", "macro_state", "patch", "tau", "discount", "collided", "contacts", "restarted"}
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and reward < 0.0  # time costs (reward.time_cost 1)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert 0.0 < info["discount"] <= 1.0 and info["tau"] > 0.0
    assert env.unwrapped is env
    assert env.metadata["render_modes"] == ["rgb_array"] and env.metadata["render_fps"] > 0


def test_spaces():
    env = cfq.make_env(HOUSE)
    assert env.action_space.n == 8 and env.action_space.start == 0
    assert env.observation_space.shape == (4,) and env.observation_space.dtype == np.float32
    assert list(env.observation_space.low[:2]) == [0.0, 0.0] and list(env.observation_space.high[:2]) == [10.0, 10.0]
    assert not env.action_space.contains(8) and env.action_space.contains(np.int64(7))
    env.action_space.seed(4)
    first = [env.action_space.sample() for _ in range(20)]
    env.action_space.seed(4)
    assert first == [env.action_space.sample() for _ in range(20)]
    assert all(env.action_space.contains(a) for a in first)


@pytest.mark.parametrize("observation,n", [("cell", 10000), ("macro", 16)])
def test_discrete_observations(observation, n):
    env = cfq.make_env(HOUSE, observation=observation, overrides=GRID)
    obs, info = env.reset(seed=2)
    assert env.observation_space.n == n
    assert env.observation_space.contains(obs)
    assert obs == (info["cell"] if observation == "cell" else info["macro_state"])


@pytest.mark.parametrize("backend", ["box2d", "grid"])
def test_same_seed_same_actions_same_observations(backend):
    env = cfq.make_env(HOUSE, overrides={"physics.backend": backend})
    actions = np.random.default_rng(0).integers(0, 8, size=200)

    def trajectory(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for a in actions:
            obs, reward, terminated, truncated, _ = env.step(int(a))
            out.append(np.append(obs, reward))
            if terminated or truncated:
                break
        return out

    first, second, other = trajectory(5), trajectory(5), trajectory(6)
    assert len(first) == len(second) and all(np.array_equal(a, b) for a, b in zip(first, second))
    assert not np.array_equal(first[0], other[0])  # another seed, another start


def test_truncated_at_the_step_cap_not_terminated():
    env = cfq.make_env(HOUSE, overrides={**GRID, "experiment.max_steps": 5})
    env.reset(seed=0)
    flags = [env.step(0)[2:4] for _ in range(5)]
    assert flags[:4] == [(False, False)] * 4
    assert flags[4] == (False, True)


def test_terminated_at_the_goal():
    # Follow the optimal policy of value iteration on the grid world: the goal is reached, not truncated.
    env = cfq.make_env(HOUSE, observation="cell", overrides=GRID)
    policy = cfq.optimum(env.scenario)["policy"]
    cell, _ = env.reset(seed=3)
    for _ in range(500):
        cell, _, terminated, truncated, _ = env.step(int(policy[cell]))
        if terminated or truncated:
            break
    assert terminated and not truncated


def test_render():
    env = cfq.make_env(HOUSE, render_mode="rgb_array")
    env.reset(seed=1)
    for _ in range(10):
        env.step(2)
    image = env.render()
    assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
    assert image.shape[0] == image.shape[1] == 400  # 100 x 100 cells, 4 pixels each
    colours = {tuple(c) for c in image.reshape(-1, 3)}
    assert (210, 40, 40) in colours and (40, 40, 48) in colours and (90, 190, 90) in colours  # robot, wall, goal
    assert cfq.make_env(HOUSE).render() is None  # no render_mode


def test_bad_input_is_a_value_error_with_the_located_message(tmp_path):
    with pytest.raises(ValueError, match=r"^--set\[1\]:1:1: learning.gamma: must be in \(0, 1\], got 7$"):
        cfq.make_env(HOUSE, overrides={"learning.gamma": 7})
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nworld: {bounds: [0, 0, 1, 1]}\ngoal: {rect: [0, 0, 1, 1]}\nrobot: {mas: 3}\n")
    with pytest.raises(ValueError, match=r"bad.yaml:4:9: robot.mas: unknown key; did you mean 'mass'\?$"):
        cfq.make_env(bad)
    with pytest.raises(ValueError, match="no variant 'nope'"):
        cfq.make_env(HOUSE, variant="nope")
    with pytest.raises(ValueError, match="observation must be one of"):
        cfq.make_env(HOUSE, observation="pixels")
    env = cfq.make_env(HOUSE)
    env.reset(seed=0)
    for action in (8, -1, 2.5, "up"):
        with pytest.raises(ValueError, match="outside the action space"):
            env.step(action)
    with pytest.raises(ValueError, match="cannot read file"):
        cfq.make_env(tmp_path / "missing.yaml")


def test_seeds_and_closing():
    env = cfq.make_env(HOUSE)
    for bad in (-1, 2**64, 1.5, "1", True):
        with pytest.raises(ValueError, match="seed must be None or an integer"):
            env.reset(seed=bad)
    env.reset(seed=2**64 - 1)
    env.close()
    with pytest.raises(RuntimeError, match="the environment is closed"):
        env.step(0)
    vec = cfq.make_vec_env(HOUSE, 2)
    with pytest.raises(ValueError, match="seed must be None or an integer"):
        vec.reset(seed=-3)
    vec.close()
    with pytest.raises(RuntimeError, match="the vector environment is closed"):
        vec.reset(seed=0)
