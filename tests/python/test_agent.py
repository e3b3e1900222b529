"""A learner written in Python runs through cfq's runner: on the same worlds and seeds as cfq's learners,
reproducibly, with its errors reported; Python's tabular Q-learning matches cfq's in distribution."""

import importlib.util
import math

import numpy as np
import pytest

import cfq
from conftest import SOURCE

spec = importlib.util.spec_from_file_location("q_learning_agent", SOURCE / "tools" / "examples" / "q_learning_agent.py")
example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(example)


def test_python_q_learning_matches_cfqs_in_distribution(tmp_path):
    result = example.compare(tmp_path, runs=20, episodes=300)
    ours, theirs = result["summary"]["cfq-q"], result["summary"]["python-q"]
    # The same update and schedules, other random numbers: the final means differ by their sampling error
    # alone. 20 runs give standard errors of about 0.22 steps (final means 11.3 and 11.2, bound 1.3); 4
    # combined standard errors is a bound a correct agent exceeds with probability 6e-5. Measured: a learning
    # rate of 0.3 alpha ends at 31.1 steps and fails; subtler departures stay inside (an epsilon that never
    # decays ends at 12.4, ties broken by argmax at 11.2): this checks that the agent learns as cfq's does,
    # not every detail.
    bound = 4 * math.hypot(ours["steps_stderr"], theirs["steps_stderr"])
    assert abs(ours["steps"] - theirs["steps"]) < bound
    assert ours["optimal_steps"] < theirs["steps"] < 3 * ours["optimal_steps"]  # it learnt
    first_block = result["curves"]["python-q"]["steps"][:, 0].mean()
    assert first_block > 2 * theirs["steps"]  # and started from nothing


def test_a_python_agent_is_reproduced_exactly_whatever_the_threads(tmp_path):
    one = example.compare(tmp_path, runs=4, episodes=60, threads=1)
    two = example.compare(tmp_path, runs=4, episodes=60, threads=2)
    for variant in ("cfq-q", "python-q"):
        assert np.array_equal(one["curves"][variant]["steps"], two["curves"][variant]["steps"])


def test_outputs_of_a_python_agent(tmp_path):
    path = tmp_path / "small-house.yaml"
    path.write_text(example.SCENARIO)
    cfq.run(path, runs=2, episodes=30, agent={"python-q": example.TabularQ}, out=tmp_path / "out",
            overrides={"output.plots": False})
    curves = (tmp_path / "out" / "curves.csv").read_text()
    assert "\npython-q,0," in curves and "\npython-q,1," in curves
    assert (tmp_path / "out" / "traces" / "python-q.csv").exists()
    assert not (tmp_path / "out" / "tables" / "python-q").exists()  # its tables are its own


class Broken(cfq.Agent):
    observation = "cell"

    def act(self, observation, info):
        return 99


class Raising(cfq.Agent):
    def act(self, observation, info):
        raise KeyError("no such thing")


def test_agent_errors_are_reported(tmp_path):
    path = tmp_path / "small-house.yaml"
    path.write_text(example.SCENARIO)
    with pytest.raises(ValueError, match=r"Broken.act returned 99, outside \[0, 8\)"):
        cfq.run(path, runs=1, episodes=2, agent=Broken)
    with pytest.raises(RuntimeError, match="Raising: KeyError: 'no such thing'"):
        cfq.run(path, runs=1, episodes=2, agent=Raising)
    with pytest.raises(ValueError, match=r"learning.algorithm python names a Python agent; run it with cfq.run"):
        cfq.run(path, runs=1, episodes=2)
    with pytest.raises(ValueError, match="agent= names no class for it"):
        cfq.run(path, runs=1, episodes=2, agent={"other": example.TabularQ})
