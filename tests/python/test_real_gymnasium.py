"""cfq against the real Gymnasium (1.4, from ../shared/ext, unpacked into the build tree by CTest's
python.real_libraries; skipped where it is not importable, as on a machine without that folder): the env checker,
make on every id with the effective cap, make_vec in every mode stepping the same episodes, rendering."""

import importlib.util
import pathlib

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium", reason="skipped: the real Gymnasium is not importable")
if not importlib.util.find_spec("gymnasium.utils.env_checker"):
    pytest.skip("skipped: this gymnasium is a stand-in, not the real library", allow_module_level=True)

import cfq  # noqa: E402  (after gymnasium: importing cfq registers its ids)
from gymnasium.utils.env_checker import check_env  # noqa: E402

from conftest import GRID, HOUSE  # noqa: E402

IDS = ["cfq/House-v0", "cfq/PaperGrid-v0", "cfq/SlipperyOil-v0", "cfq/SlipperyNormal-v0", "cfq/Depot-v0"]
pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")  # Gymnasium's warnings on unbounded velocities


def test_the_real_gymnasium_is_the_one_tested():
    assert gymnasium.__version__.startswith("1."), gymnasium.__version__
    assert "stub" not in pathlib.Path(gymnasium.__file__).parts


@pytest.mark.parametrize("backend", ["grid", "box2d"])
@pytest.mark.parametrize("observation", ["position", "cell", "macro"])
def test_gymnasiums_env_checker_passes(backend, observation):
    env = cfq.make_env(HOUSE, overrides={"physics.backend": backend}, observation=observation,
                       render_mode="rgb_array")
    check_env(env, skip_render_check=False)
    check_env(cfq.make_env(HOUSE, overrides={"physics.backend": backend}, observation=observation))


@pytest.mark.parametrize("env_id", IDS)
def test_make_on_every_id_caps_episodes_at_the_effective_max_steps(env_id):
    registered = gymnasium.spec(env_id).kwargs["path"]
    assert gymnasium.make(env_id).spec.max_episode_steps == cfq.load_scenario(registered).max_steps
    env = gymnasium.make(env_id, overrides={"experiment.max_steps": 50, "physics.backend": "grid"})
    assert env.spec.max_episode_steps == 50, env.spec
    env.reset(seed=2)
    flags = []
    for _ in range(50):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        flags.append(terminated or truncated)
        if terminated:
            break
    assert flags[-1] and not any(flags[:-1]), flags  # ended at the goal or at step 50, not before
    # make's own cap stays Gymnasium's outer TimeLimit, as for every Gymnasium id
    assert gymnasium.make(env_id, max_episode_steps=10).spec.max_episode_steps == 10


def test_scenario_id_takes_any_file_and_says_when_the_path_is_missing():
    env = gymnasium.make("cfq/Scenario-v0", path=str(HOUSE), overrides=GRID)
    assert env.spec.max_episode_steps == cfq.load_scenario(HOUSE).max_steps
    assert env.unwrapped.description["name"] == "house"
    with pytest.raises(ValueError, match=r'path="my.yaml"'):
        gymnasium.make("cfq/Scenario-v0")


def episodes(vec, steps, seed):
    """Observations, rewards and flags of `steps` steps of fixed actions from reset(seed)."""
    obs, _ = vec.reset(seed=seed)
    out = [obs.copy()]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = vec.step(rng.integers(0, 8, size=vec.num_envs))
        out += [obs.copy(), reward.copy(), terminated.copy(), truncated.copy()]
    vec.close()
    return out


@pytest.mark.parametrize("backend", ["grid", "box2d"])
def test_make_vec_reaches_the_cpp_vector_env_and_every_mode_steps_the_same_episodes(backend):
    kwargs = {"overrides": {"physics.backend": backend}, "max_episode_steps": 12}  # autoresets within the steps
    default = gymnasium.make_vec("cfq/House-v0", 3, **kwargs)
    assert isinstance(default, cfq.CfqVectorEnv) and default.scenario.max_steps == 12
    assert default.spec.kwargs["vectorization_mode"] == "vector_entry_point"
    assert default.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.NEXT_STEP
    reference = episodes(default, 30, seed=4)
    for mode in ("vector_entry_point", "sync", "async"):
        vec = gymnasium.make_vec("cfq/House-v0", 3, vectorization_mode=mode, **kwargs)
        got = episodes(vec, 30, seed=4)
        assert all(np.array_equal(a, b) for a, b in zip(reference, got)), mode


def test_vector_render_gives_a_tuple_of_frames_like_gymnasiums_sync_vector_env():
    kwargs = {"overrides": GRID, "render_mode": "rgb_array"}
    ours = gymnasium.make_vec("cfq/House-v0", 2, **kwargs)
    theirs = gymnasium.make_vec("cfq/House-v0", 2, vectorization_mode="sync", **kwargs)
    for vec in (ours, theirs):
        vec.reset(seed=1)
        vec.step(np.array([1, 5]))
    a, b = ours.render(), theirs.render()
    assert isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b) == 2
    assert all(np.array_equal(x, y) for x, y in zip(a, b))


def test_render_mode_human_is_gymnasiums_human_rendering():
    env = gymnasium.make("cfq/House-v0", overrides=GRID, render_mode="human")
    assert type(env).__name__ == "HumanRendering" and env.render_mode == "human"
    if importlib.util.find_spec("pygame") is None:  # Gymnasium's own words, as for its classic-control envs
        with pytest.raises(gymnasium.error.DependencyNotInstalled, match="pygame is not installed"):
            env.reset(seed=0)
    with pytest.raises(ValueError, match="render_mode"):
        cfq.make_env(HOUSE, render_mode="human")  # cfq's own environment draws arrays only


def test_a_pickled_made_environment_replays_step_for_step():
    import pickle
    env = gymnasium.make("cfq/House-v0", overrides={"physics.backend": "box2d", "experiment.max_steps": 30})
    copy = pickle.loads(pickle.dumps(env))
    assert copy.spec.max_episode_steps == 30
    for e in (env, copy):
        e.reset(seed=8)
    for action in [0, 1, 2, 3, 4, 5, 6, 7] * 3:
        a, b = env.step(action), copy.step(action)
        assert np.array_equal(a[0], b[0]) and a[1:4] == b[1:4]

