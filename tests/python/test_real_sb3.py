"""cfq against the real Stable-Baselines3 (2.9, from ../shared/ext, with Debian's python3-torch; unpacked into the
build tree by CTest's python.real_libraries, skipped where it is not importable): SB3's env checker, PPO and DQN
training on cfq.sb3.make_vec_env, VecNormalize and VecMonitor over it, a model saved and loaded, and cfq.sb3's
steps, infos and reset_infos equal to SB3's own DummyVecEnv over cfq.make_env."""

import importlib.util
import pathlib

import numpy as np
import pytest

pytest.importorskip("torch", reason="skipped: torch (Debian's python3-torch) is not importable")
sb3 = pytest.importorskip("stable_baselines3", reason="skipped: the real Stable-Baselines3 is not importable")
if not importlib.util.find_spec("stable_baselines3.common.env_checker"):
    pytest.skip("skipped: this stable_baselines3 is a stand-in, not the real library", allow_module_level=True)

import cfq  # noqa: E402
import cfq.sb3  # noqa: E402
from stable_baselines3.common.env_checker import check_env  # noqa: E402
from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize  # noqa: E402

from conftest import HOUSE  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")
GRID_CAPPED = {"physics.backend": "grid", "experiment.max_steps": 60}  # episodes end within a few hundred steps


def test_the_real_sb3_is_the_one_tested():
    assert sb3.__version__.startswith("2."), sb3.__version__
    assert "stub" not in pathlib.Path(sb3.__file__).parts


@pytest.mark.parametrize("backend", ["grid", "box2d"])
def test_sb3s_env_checker_passes(backend):
    check_env(cfq.make_env(HOUSE, overrides={"physics.backend": backend}), warn=True)


@pytest.mark.parametrize("backend", ["grid", "box2d"])
def test_cfq_sb3_equals_dummy_vec_env_over_make_env_step_for_step_infos_included(backend):
    overrides = {"physics.backend": backend, "experiment.max_steps": 25}
    ours = cfq.sb3.make_vec_env(HOUSE, 3, overrides=overrides)
    theirs = DummyVecEnv([lambda: cfq.make_env(HOUSE, overrides=overrides) for _ in range(3)])
    for venv in (ours, theirs):
        venv.seed(5)
    a, b = ours.reset(), theirs.reset()
    assert np.array_equal(a, b) and ours.reset_infos == theirs.reset_infos
    rng = np.random.default_rng(2)
    ended = 0
    for _ in range(60):
        actions = rng.integers(0, 8, size=3)
        oa, ra, da, ia = ours.step(actions)
        ob, rb, db, ib = theirs.step(actions)
        assert np.array_equal(oa, ob) and np.array_equal(ra, rb) and np.array_equal(da, db)
        for x, y in zip(ia, ib):
            assert x.keys() == y.keys(), (x.keys(), y.keys())
            for key in x:
                assert np.array_equal(x[key], y[key]), key
        assert ours.reset_infos == theirs.reset_infos
        ended += int(da.sum())
    assert ended >= 3


@pytest.mark.parametrize("algorithm", ["PPO", "DQN"])
def test_ppo_and_dqn_train_on_cfq_sb3_with_vec_normalize_and_vec_monitor_and_reload(algorithm, tmp_path):
    venv = VecNormalize(VecMonitor(cfq.sb3.make_vec_env(HOUSE, 4, overrides=GRID_CAPPED)), norm_reward=False)
    cls = getattr(sb3, algorithm)
    small = {"n_steps": 256, "batch_size": 128} if algorithm == "PPO" else {"learning_starts": 500}
    model = cls("MlpPolicy", venv, seed=0, **small).learn(3000)
    assert model.num_timesteps >= 3000
    assert len(model.ep_info_buffer) >= 10  # VecMonitor saw the capped episodes end
    assert all(info["l"] <= 60 for info in model.ep_info_buffer)
    obs = venv.reset()
    before = model.predict(obs, deterministic=True)[0]
    model.save(tmp_path / "model")
    with cfq.sb3.trusted_torch_load():  # Debian's torch 1.13 under SB3 2.9 (docs/python.md)
        loaded = cls.load(tmp_path / "model", env=venv)
    assert np.array_equal(loaded.predict(obs, deterministic=True)[0], before)


def test_vec_env_render_and_get_images_give_frames():
    venv = cfq.sb3.make_vec_env(HOUSE, 4, overrides=GRID_CAPPED, render_mode="rgb_array")
    venv.reset()
    frames = venv.get_images()
    assert len(frames) == 4 and all(f.ndim == 3 and f.dtype == np.uint8 for f in frames)
    tiled = venv.render(mode="rgb_array")  # SB3 tiles the frames into one image
    assert tiled.ndim == 3 and tiled.shape[0] >= frames[0].shape[0] * 2
