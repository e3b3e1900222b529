"""The vector environment equals N single environments step for step, with Gymnasium 1.x's NEXT_STEP
autoreset, whatever the thread count."""

import pickle

import numpy as np
import pytest

import cfq
from conftest import HOUSE, RESET_NEEDED

N = 4


def single_envs(overrides, observation="position"):
    return [cfq.make_env(HOUSE, overrides=overrides, observation=observation) for _ in range(N)]


@pytest.mark.parametrize("backend", ["box2d", "grid"])
def test_vector_equals_single_environments(backend):
    overrides = {"physics.backend": backend, "experiment.max_steps": 40}  # episodes end: autoreset happens
    vec = cfq.make_vec_env(HOUSE, N, overrides=overrides, threads=2)
    singles = single_envs(overrides)
    obs, info = vec.reset(seed=10)
    assert obs.shape == (N, 4) and obs.dtype == np.float32
    for i, env in enumerate(singles):
        single_obs, _ = env.reset(seed=10 + i)
        assert np.array_equal(obs[i], single_obs)
    rng = np.random.default_rng(1)
    ended = [False] * N
    resets = 0
    for _ in range(120):
        actions = rng.integers(0, 8, size=N)
        obs, reward, terminated, truncated, info = vec.step(actions)
        for i, env in enumerate(singles):
            if ended[i]:  # NEXT_STEP: this step resets, the action is ignored
                expected, _ = env.reset()
                assert info["reset"][i] and reward[i] == 0.0 and not terminated[i] and not truncated[i]
                ended[i] = False
                resets += 1
            else:
                expected, r, term, trunc, _ = env.step(int(actions[i]))
                assert reward[i] == r and terminated[i] == term and truncated[i] == trunc
                ended[i] = term or trunc
            assert np.array_equal(obs[i], expected)
    assert resets >= N  # every environment was truncated at 40 steps at least once


def test_thread_count_does_not_change_the_results():
    def steps(threads):
        vec = cfq.make_vec_env(HOUSE, 8, threads=threads, observation="cell")
        out = [vec.reset(seed=3)[0]]
        rng = np.random.default_rng(2)
        for _ in range(50):
            out.append(vec.step(rng.integers(0, 8, size=8))[0])
        return np.stack(out)

    assert np.array_equal(steps(1), steps(2))
    assert np.array_equal(steps(None), steps(0))  # the default (one thread) and all cores alike


def test_the_default_is_one_thread():
    # docs/python.md: a barrier per step makes more threads collapse on a loaded machine.
    assert cfq._cfq.default_vector_threads == 1
    vec = cfq.make_vec_env(HOUSE, 8)
    assert vec._options["threads"] == 1
    assert pickle.loads(pickle.dumps(vec))._options["threads"] == 1


def test_spaces_and_bad_actions():
    vec = cfq.make_vec_env(HOUSE, 3, observation="macro")
    assert vec.num_envs == 3 and vec.single_action_space.n == 8
    assert vec.observation_space.shape == (3,) and vec.single_observation_space.n == 16
    obs, _ = vec.reset(seed=0)
    assert vec.observation_space.contains(obs)
    assert "autoreset_mode" in vec.metadata
    for bad in ([0, 1], [0, 1, 8], [0.5, 1, 2]):
        with pytest.raises(ValueError, match="actions must"):
            vec.step(np.asarray(bad))
    with pytest.raises(ValueError, match=r"num_envs must be an integer in \[1, 4096\], got 0"):
        cfq.make_vec_env(HOUSE, 0)


def test_copy_false_overwrites_the_same_arrays_with_the_same_numbers():
    copied = cfq.make_vec_env(HOUSE, 4, threads=2)
    kept = cfq.make_vec_env(HOUSE, 4, threads=2, copy=False)
    copied.reset(seed=7)
    kept.reset(seed=7)
    rng = np.random.default_rng(3)
    first = None
    for _ in range(30):
        actions = rng.integers(0, 8, size=4)
        a = copied.step(actions)
        b = kept.step(actions)
        if first is None:
            first = b
        assert b[0] is first[0] and b[4]["cell"] is first[4]["cell"]  # the same arrays, overwritten
        for x, y in zip(a[:4], b[:4]):
            assert np.array_equal(x, y)
        for key in a[4]:
            assert np.array_equal(a[4][key], b[4][key])


def test_infos_follow_gymnasiums_vector_conventions():
    for copy in (True, False):
        vec = cfq.make_vec_env(HOUSE, 3, overrides={"physics.backend": "grid"}, copy=copy)
        _, info = vec.reset(seed=1)
        for _ in range(2):
            _, _, _, _, info = vec.step(np.array([0, 1, 2]))
        keys = [k for k in info if not k.startswith("_")]
        assert {"cell", "macro_state", "patch", "tau", "time", "discount", "collided", "contacts"} <= set(keys)
        for key in keys:
            assert info["_" + key].dtype == np.bool_ and info["_" + key].all()  # every environment has it
            assert not info["_" + key].flags.writeable  # one shared array of trues, so read-only
        for key in ("cell", "macro_state", "patch", "contacts"):
            assert info[key].dtype == np.int64
        assert np.array_equal(info["time"], [2.0, 2.0, 2.0])  # the grid world's time counts steps


def test_any_list_of_seeds_with_none_entries():
    a = cfq.make_vec_env(HOUSE, 3, overrides={"physics.backend": "grid"})
    b = cfq.make_vec_env(HOUSE, 3, overrides={"physics.backend": "grid"})
    first = a.reset(seed=[5, None, 7])[0]
    assert np.array_equal(first[[0, 2]], b.reset(seed=5)[0][[0, 2]])  # seed 5 gives environments 5, 6, 7
    assert np.array_equal(a.reset(seed=[9, 3, 2**64 - 1])[0][1], b.reset(seed=[None, 3, None])[0][1])
    with pytest.raises(ValueError, match="must hold num_envs"):
        a.reset(seed=[1, 2])
    with pytest.raises(ValueError, match="seed must be None or an integer"):
        a.reset(seed=[1, 2, 2**64])


def test_same_step_autoreset_keeps_the_final_observation():
    overrides = {"physics.backend": "grid", "experiment.max_steps": 30}
    vec = cfq.make_vec_env(HOUSE, N, overrides=overrides, observation="cell", autoreset="same_step")
    singles = single_envs(overrides, observation="cell")
    obs, info = vec.reset(seed=5)
    assert not info["_final_obs"].any()
    for i, env in enumerate(singles):
        env.reset(seed=5 + i)
    rng = np.random.default_rng(4)
    ended = 0
    for _ in range(70):
        actions = rng.integers(0, 8, size=N)
        obs, reward, terminated, truncated, info = vec.step(actions)
        for i, env in enumerate(singles):
            expected, r, term, trunc, step_info = env.step(int(actions[i]))
            assert reward[i] == r and terminated[i] == term and truncated[i] == trunc
            assert info["_final_obs"][i] == (term or trunc) == info["_final_info"][i]
            if term or trunc:
                assert info["final_obs"][i] == expected
                # Gymnasium's SAME_STEP: the ended step's info in final_info, the new episode's first beside
                # the new observation.
                assert {k: info["final_info"][k][i] for k in step_info} == step_info
                assert info["final_info"]["_tau"][i] and info["final_info"]["tau"][i] > 0
                expected, step_info = env.reset()
                ended += 1
            assert obs[i] == expected
            assert {k: info[k][i] for k in step_info} == step_info
    assert ended >= N
    with pytest.raises(ValueError, match="autoreset"):
        cfq.make_vec_env(HOUSE, 2, autoreset="later")


@pytest.mark.parametrize("autoreset", ["next_step", "same_step"])
def test_render_gives_each_environments_frame_as_a_single_environment_draws_it(autoreset):
    overrides = {"physics.backend": "box2d", "experiment.max_steps": 6}  # an autoreset within the steps
    vec = cfq.make_vec_env(HOUSE, 2, overrides=overrides, render_mode="rgb_array", autoreset=autoreset)
    singles = [cfq.make_env(HOUSE, overrides=overrides, render_mode="rgb_array") for _ in range(2)]
    with pytest.raises(RESET_NEEDED):
        vec.render()
    vec.reset(seed=3)
    for i, env in enumerate(singles):
        env.reset(seed=3 + i)
    ended = [False, False]
    for step in range(9):
        vec.step(np.array([step % 8, 2]))
        for i, env in enumerate(singles):
            if ended[i] and autoreset == "next_step":
                env.reset()
                ended[i] = False
                continue
            *_, term, trunc, _ = env.step([step % 8, 2][i])
            if term or trunc:
                if autoreset == "same_step":
                    env.reset()
                else:
                    ended[i] = True
        frames = vec.render()
        assert isinstance(frames, tuple) and len(frames) == 2
        for i, env in enumerate(singles):
            assert np.array_equal(frames[i], env.render()), (step, i)
    assert cfq.make_vec_env(HOUSE, 2).render() is None  # no render_mode: nothing drawn, as Gymnasium's
    with pytest.raises(ValueError, match="render_mode"):
        cfq.make_vec_env(HOUSE, 2, render_mode="human")
