"""N environments of one scenario stepped in C++ in one call, over threads: Gymnasium 1.x's vector
environment API (reset, step with batched numpy arrays, single_* and batched spaces), autoreset in its
NEXT_STEP mode: the step after an episode ends resets that environment, ignoring its action, and returns the
new episode's first observation with reward 0 and neither flag set (info["reset"] marks those entries)."""

import numpy as np

from . import _cfq, spaces
from .env import checked_seed, load_scenario, observation_space, OBSERVATIONS

try:  # pragma: no cover
    import gymnasium as _gym
    _VectorBase = _gym.vector.VectorEnv
    _NEXT_STEP = _gym.vector.AutoresetMode.NEXT_STEP
except (ImportError, AttributeError):
    _gym = None
    _VectorBase = object
    _NEXT_STEP = "NextStep"


class CfqVectorEnv(_VectorBase):
    metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}

    def __init__(self, scenario, num_envs, observation="position", threads=0, copy=True):
        if observation not in OBSERVATIONS:
            raise ValueError(f"observation must be one of {', '.join(OBSERVATIONS)}, got {observation!r}")
        self.scenario = scenario
        self.observation = observation
        # copy=False, as Gymnasium's vector environments offer it: every step returns the same arrays,
        # overwritten in place (no array is created per step); keep a copy of what must outlive a step.
        self._world = _cfq.VectorWorld(scenario, int(num_envs), int(threads), observation, bool(copy))
        self.num_envs = self._world.num_envs
        self.description = self._world.describe()
        d = self.description
        self.single_action_space = spaces.discrete(d["actions"])
        self.action_space = spaces.multi_discrete([d["actions"]] * self.num_envs)
        self.single_observation_space = observation_space(d, observation)
        if observation == "position":
            low = np.broadcast_to(self.single_observation_space.low, (self.num_envs, 4))
            high = np.broadcast_to(self.single_observation_space.high, (self.num_envs, 4))
            self.observation_space = spaces.box(low, high)
        else:
            self.observation_space = spaces.multi_discrete([self.single_observation_space.n] * self.num_envs)
        self.render_mode = None
        self.spec = None
        self.closed = False

    def reset(self, *, seed=None, options=None):
        """Environment i starts from seed + i when a seed is given (seed may also be a list, one per
        environment, as long as they are consecutive)."""
        if isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs or list(seed) != list(range(seed[0], seed[0] + len(seed))):
                raise ValueError("a list of seeds must hold num_envs consecutive integers")
            seed = seed[0]
        return self._live().reset(checked_seed(seed))

    def step(self, actions):
        """One decision in every environment: (observations, rewards, terminations, truncations, infos)."""
        if not isinstance(actions, np.ndarray) or actions.dtype.kind not in "iu":
            actions = np.asarray(actions)
            if actions.dtype.kind not in "iu":
                raise ValueError(f"actions must be {self.num_envs} integers, got {actions.dtype}")
        return self._live().step(actions)  # checks the shape and the range (ValueError)

    def close(self):
        self._world = None
        self.closed = True

    @property
    def unwrapped(self):
        return self

    def _live(self):
        if self._world is None:
            raise RuntimeError("the vector environment is closed")
        return self._world


def make_vec_env(path, num_envs, variant=None, overrides=None, observation="position", threads=0, copy=True):
    """num_envs environments of scenario file `path`, stepped over `threads` C++ threads (0 = all cores).
    copy=False returns the same arrays at every step, overwritten in place (Gymnasium's `copy` option)."""
    return CfqVectorEnv(load_scenario(path, variant, overrides), num_envs, observation=observation, threads=threads,
                        copy=copy)
