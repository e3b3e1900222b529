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
