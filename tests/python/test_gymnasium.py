"""With gymnasium importable, the environments are gymnasium.Env and their spaces gymnasium's; without it,
cfq's stand-ins. The stand-in package in stub/ plays gymnasium, in a fresh interpreter."""

import os
import pathlib
import subprocess
import sys

import pytest

import cfq

STUB = pathlib.Path(__file__).parent / "stub"
CHECK = """
import gymnasium, cfq, numpy as np
env = cfq.make_env({path!r})
assert isinstance(env, gymnasium.Env)
assert getattr(env.action_space, "stub", False) and getattr(env.observation_space, "stub", False)
try:
    env.step(0)
    raise AssertionError("a step before reset passed")
except gymnasium.error.ResetNeeded:
    pass
obs, info = env.reset(seed=1)
assert env.observation_space.contains(obs) and env.action_space.contains(np.int64(3))
vec = cfq.make_vec_env({path!r}, 2, observation="cell")
assert isinstance(vec, gymnasium.vector.VectorEnv)
assert vec.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.NEXT_STEP
assert getattr(vec.observation_space, "stub", False)
print("gymnasium path ok")
"""


def test_with_gymnasium_the_env_is_a_gymnasium_env():
    from conftest import HOUSE
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(STUB), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-c", CHECK.format(path=str(HOUSE))], env=env, capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    assert "gymnasium path ok" in done.stdout


def test_without_gymnasium_the_spaces_are_cfqs_own():
    try:
        import gymnasium  # noqa: F401
        pytest.skip("this interpreter has gymnasium: the stand-in spaces are not used")
    except ImportError:
        pass
    env = cfq.make_env(pathlib.Path(__file__).parents[2] / "scenarios" / "house" / "base.yaml")
    assert type(env.action_space).__module__ == "cfq.spaces"
    assert type(env.observation_space).__name__ == "Box"


REGISTERED = """
import gymnasium, cfq, numpy as np
ids = sorted(i for i in gymnasium.envs.registration.registry if i.startswith("cfq/"))
assert ids == ["cfq/Depot-v0", "cfq/House-v0", "cfq/PaperGrid-v0", "cfq/Scenario-v0", "cfq/SlipperyNormal-v0",
               "cfq/SlipperyOil-v0"], ids
env = gymnasium.make("cfq/House-v0", overrides={{"physics.backend": "grid"}})
assert env.spec.id == "cfq/House-v0" and env.spec.max_episode_steps == 20000, env.spec
assert env.description["backend"] == "grid"
obs, info = env.reset(seed=3)
assert np.array_equal(obs, cfq.make_env({house!r}, overrides={{"physics.backend": "grid"}}).reset(seed=3)[0])
short = gymnasium.make("cfq/House-v0", overrides={{"physics.backend": "grid", "experiment.max_steps": 7}})
assert short.spec.max_episode_steps == 7, short.spec  # the effective cap, overrides applied
short.reset(seed=1)
assert [short.step(0)[3] for _ in range(7)] == [False] * 6 + [True]
any_file = gymnasium.make("cfq/Scenario-v0", path={base!r})
assert any_file.spec.id == "cfq/Scenario-v0" and any_file.description["name"] == "house"
assert any_file.spec.max_episode_steps == cfq.load_scenario({base!r}).max_steps
try:
    gymnasium.make("cfq/Scenario-v0")
    raise AssertionError("cfq/Scenario-v0 without a path passed")
except ValueError as e:
    assert "path=" in str(e), e
vec = gymnasium.make_vec("cfq/PaperGrid-v0", num_envs=2)
assert isinstance(vec, cfq.CfqVectorEnv) and vec.num_envs == 2  # the C++ vector environment
capped = gymnasium.make_vec("cfq/PaperGrid-v0", num_envs=2, max_episode_steps=5)
assert capped.scenario.max_steps == 5
sync = gymnasium.make_vec("cfq/PaperGrid-v0", num_envs=2, vectorization_mode="sync")
assert sync.num_envs == 2 and sync.envs[0].spec.id == "cfq/PaperGrid-v0"
import importlib; importlib.reload(cfq)  # a second registration leaves the ids as they are
print("registered ok")
"""


def test_importing_cfq_registers_gymnasium_ids_for_the_shipped_scenarios():
    from conftest import HOUSE, SOURCE
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(STUB), os.environ.get("PYTHONPATH", "")]))
    code = REGISTERED.format(house=str(SOURCE / "scenarios" / "house.yaml"), base=str(HOUSE))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "registered ok" in done.stdout
