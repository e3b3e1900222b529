"""cfq.sb3 against a stand-in of Stable-Baselines3's VecEnv (stub/stable_baselines3, in a fresh interpreter):
SB3's conventions (SAME_STEP autoreset with terminal_observation, dones, TimeLimit.truncated, seed() before
reset()) and the same trajectories as N single environments, on both backends."""

import os
import subprocess
import sys

import pytest

from test_gymnasium import STUB

CHECK = """
import numpy as np
import cfq, cfq.sb3
from stable_baselines3.common.vec_env import VecEnv
N = 4
overrides = {{"physics.backend": {backend!r}, "experiment.max_steps": 40}}  # episodes end: autoreset happens
venv = cfq.sb3.make_vec_env({path!r}, N, overrides=overrides, threads=2)
assert isinstance(venv, VecEnv) and venv.num_envs == N
assert venv.action_space.n == 8 and venv.observation_space.shape == (4,)
assert venv.get_attr("render_mode") == [None] * N and venv.env_is_wrapped(object) == [False] * N
try:
    venv.env_method("render")
    raise AssertionError("env_method passed")
except AttributeError:
    pass
singles = [cfq.make_env({path!r}, overrides=overrides) for _ in range(N)]
assert venv.seed(10) == [10, 11, 12, 13]
obs = venv.reset()
assert obs.shape == (N, 4) and obs.dtype == np.float32
for i, env in enumerate(singles):
    first, first_info = env.reset(seed=10 + i)
    assert np.array_equal(obs[i], first) and venv.reset_infos[i] == first_info
rng = np.random.default_rng(1)
ended = truncations = 0
for _ in range(120):
    actions = rng.integers(0, 8, size=N)
    obs, rewards, dones, infos = venv.step(actions)
    assert rewards.dtype == np.float32 and dones.dtype == bool and len(infos) == N
    for i, env in enumerate(singles):
        expected, r, term, trunc, step_info = env.step(int(actions[i]))
        assert np.float32(r) == rewards[i] and dones[i] == (term or trunc)
        # cfq's keys as DummyVecEnv over make_env gives them: the step's (at an end, the ended step's)
        assert {{k: infos[i][k] for k in step_info}} == step_info, (infos[i], step_info)
        if dones[i]:  # SAME_STEP: the last observation in the info, the next episode's first returned
            assert np.array_equal(infos[i]["terminal_observation"], expected)
            assert infos[i]["TimeLimit.truncated"] == (trunc and not term)
            expected, first_info = env.reset()
            assert venv.reset_infos[i] == first_info
            ended += 1
            truncations += infos[i]["TimeLimit.truncated"]
        else:
            assert "terminal_observation" not in infos[i]
        assert np.array_equal(obs[i], expected), (i, obs[i], expected)
assert ended >= N and truncations >= 1, (ended, truncations)
venv.close()
assert venv.get_images() == [None] * N
drawn = cfq.sb3.make_vec_env({path!r}, 2, overrides=overrides, render_mode="rgb_array")
assert drawn.render_mode == "rgb_array" and drawn.get_attr("render_mode") == ["rgb_array"] * 2
drawn.reset()
frames = drawn.get_images()
assert len(frames) == 2 and frames[0].ndim == 3 and frames[0].dtype == np.uint8
print("sb3 ok", ended)
"""


@pytest.mark.parametrize("backend", ["box2d", "grid"])
def test_sb3_vec_env_follows_sb3s_conventions_and_equals_single_envs(backend):
    from conftest import HOUSE
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(STUB), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-c", CHECK.format(path=str(HOUSE), backend=backend)], env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "sb3 ok" in done.stdout


def test_cfq_does_not_import_sb3():
    code = "import sys, cfq; assert 'stable_baselines3' not in sys.modules; print('ok')"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(STUB), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0 and "ok" in done.stdout, done.stderr
