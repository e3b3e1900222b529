"""Gymnasium ids for cfq's shipped scenarios, registered when gymnasium is importable (importing cfq does it):
gymnasium.make("cfq/House-v0"), gymnasium.make_vec("cfq/House-v0", 4), and cfq/Scenario-v0 for any file,
gymnasium.make("cfq/Scenario-v0", path="my.yaml").

An id's cap is its effective scenario's experiment.max_steps, overrides applied: the entry point wraps the
environment in Gymnasium's TimeLimit at that cap (the environment truncates there itself too, at the same step),
so that env.spec.max_episode_steps is the cap the episodes end at. The registry's spec therefore has no
max_episode_steps of its own (it could not know the overrides). gymnasium.make_vec reaches cfq's C++ vector
environment (the ids' vector_entry_point); vectorization_mode="sync" or "async" gives Gymnasium's own."""

import os
import pathlib

from . import _paths
from .env import CfqEnv, make_env, overrides_list
from .vector import make_vec_env

# id name -> the shipped scenario file, below the scenarios folder.
SHIPPED = {
    "House": "house.yaml",
    "PaperGrid": "paper/base.yaml",
    "SlipperyOil": "slippery/oil.yaml",
    "SlipperyNormal": "slippery/normal.yaml",
    "Depot": "maps/depot.yaml",
}
ENTRY_POINT = "cfq.registration:make_registered"
VECTOR_ENTRY_POINT = "cfq.registration:make_registered_vector"


def scenarios_dir():
    """The shipped scenarios: $CFQ_SCENARIOS when set, else where this build or installation put them."""
    return pathlib.Path(os.environ.get("CFQ_SCENARIOS", _paths.SCENARIOS_DIR))


def _needs_path(path):
    if path is None:
        raise ValueError("cfq/Scenario-v0 needs the scenario file: gymnasium.make(\"cfq/Scenario-v0\", "
                         "path=\"my.yaml\")")
    return path


def make_registered(path=None, variant=None, overrides=None, observation="position", render_mode=None):
    """The environment behind every cfq id: make_env's, inside Gymnasium's TimeLimit at the effective cap."""
    import gymnasium

    env = make_env(_needs_path(path), variant=variant, overrides=overrides, observation=observation,
                   render_mode=render_mode)
    return gymnasium.wrappers.TimeLimit(env, int(env.scenario.max_steps))


# Gymnasium's make reads the entry point's metadata: with it, render_mode="human" gets Gymnasium's
# HumanRendering over rgb_array (pygame's window; without pygame, Gymnasium's own DependencyNotInstalled).
make_registered.metadata = CfqEnv.metadata


def make_registered_vector(num_envs=1, path=None, variant=None, overrides=None, observation="position",
                           threads=None, copy=True, autoreset="next_step", render_mode=None, max_episode_steps=None):
    """gymnasium.make_vec's vector entry point: cfq's C++ vector environment. max_episode_steps (make_vec
    passes it when given) sets experiment.max_steps, where every environment truncates."""
    overrides = overrides_list(overrides)
    if max_episode_steps is not None:  # the last override wins, as on cfq's command line
        overrides.append(f"experiment.max_steps={int(max_episode_steps)}")
    return make_vec_env(_needs_path(path), num_envs, variant=variant, overrides=overrides, observation=observation,
                        threads=threads, copy=copy, autoreset=autoreset, render_mode=render_mode)


def register_envs(gym):
    """Registers cfq/<Name>-v0 for each shipped scenario that is there, and cfq/Scenario-v0; ids already
    registered are left as they are (a second import, a reload)."""
    registered = set(gym.envs.registration.registry)
    for name, file in SHIPPED.items():
        env_id = f"cfq/{name}-v0"
        path = scenarios_dir() / file
        if env_id in registered or not path.is_file():
            continue
        gym.register(id=env_id, entry_point=ENTRY_POINT, vector_entry_point=VECTOR_ENTRY_POINT,
                     kwargs={"path": str(path)})
    if "cfq/Scenario-v0" not in registered:
        gym.register(id="cfq/Scenario-v0", entry_point=ENTRY_POINT, vector_entry_point=VECTOR_ENTRY_POINT)
