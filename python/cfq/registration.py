"""Gymnasium ids for cfq's shipped scenarios, registered when gymnasium is importable (importing cfq does it):
gymnasium.make("cfq/House-v0"), gymnasium.make_vec("cfq/House-v0", 4), and cfq/Scenario-v0 for any file,
gymnasium.make("cfq/Scenario-v0", path="my.yaml"). Each id's max_episode_steps is its scenario's
experiment.max_steps (the environment truncates there itself too, at the same step)."""

import os
import pathlib

from . import _cfq, _paths

# id name -> the shipped scenario file, below the scenarios folder.
SHIPPED = {
    "House": "house.yaml",
    "PaperGrid": "paper/base.yaml",
    "SlipperyOil": "slippery/oil.yaml",
    "SlipperyNormal": "slippery/normal.yaml",
    "Depot": "maps/depot.yaml",
}
ENTRY_POINT = "cfq.env:make_env"


def scenarios_dir():
    """The shipped scenarios: $CFQ_SCENARIOS when set, else where this build or installation put them."""
    return pathlib.Path(os.environ.get("CFQ_SCENARIOS", _paths.SCENARIOS_DIR))


def register_envs(gym):
    """Registers cfq/<Name>-v0 for each shipped scenario that is there, and cfq/Scenario-v0; ids already
    registered are left as they are (a second import, a reload)."""
    registered = set(gym.envs.registration.registry)
    for name, file in SHIPPED.items():
        env_id = f"cfq/{name}-v0"
        path = scenarios_dir() / file
        if env_id in registered or not path.is_file():
            continue
        max_steps = _cfq.load_scenarios(str(path), [])[0].max_steps
        gym.register(id=env_id, entry_point=ENTRY_POINT, kwargs={"path": str(path)}, max_episode_steps=max_steps)
    if "cfq/Scenario-v0" not in registered:
        gym.register(id="cfq/Scenario-v0", entry_point=ENTRY_POINT)
