"""N environments of one scenario stepped in C++ in one call, over threads: Gymnasium 1.x's vector
environment API (reset, step with batched numpy arrays, single_* and batched spaces), autoreset in its
NEXT_STEP mode: the step after an episode ends resets that environment, ignoring its action, and returns the
new episode's first observation with reward 0 and neither flag set (info["reset"] marks those entries).
render_mode="rgb_array" draws every environment as CfqEnv does: render() gives a tuple of frames, Gymnasium's
convention for vector environments."""

import collections

import numpy as np

from . import _cfq, spaces
from .env import (CfqEnv, checked_seed, closed_error, entropy_seed, load_scenario, observation_space,
                  reset_needed, scenario_from_yaml, OBSERVATIONS)
from .picture import draw, floor

try:  # pragma: no cover
    import gymnasium as _gym
    _VectorBase = _gym.vector.VectorEnv
    _NEXT_STEP = _gym.vector.AutoresetMode.NEXT_STEP
    _SAME_STEP = _gym.vector.AutoresetMode.SAME_STEP
except (ImportError, AttributeError):
    _gym = None
    _VectorBase = object
    _NEXT_STEP = "NextStep"
    _SAME_STEP = "SameStep"


class CfqVectorEnv(_VectorBase):
    metadata = {"autoreset_mode": _NEXT_STEP, **CfqEnv.metadata}

    def __init__(self, scenario, num_envs, observation="position", threads=None, copy=True, autoreset="next_step",
                 render_mode=None, path_length=200):
        if observation not in OBSERVATIONS:
            raise ValueError(f"observation must be one of {', '.join(OBSERVATIONS)}, got {observation!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        limit = _cfq.max_vector_environments
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or not 1 <= num_envs <= limit:
            raise ValueError(f"num_envs must be an integer in [1, {limit}], got {num_envs!r}")
        self.scenario = scenario
        self.observation = observation
        if threads is None:  # one thread: a barrier per step makes more of them fragile on a loaded machine
            threads = _cfq.default_vector_threads
        elif isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
            # int(2.5) would quietly run on 2 (issue 32); the C++ side bounds the count itself.
            raise ValueError(f"threads must be an integer, got {threads!r}")
        self._options = {"num_envs": int(num_envs), "threads": int(threads), "copy": bool(copy),
                         "autoreset": autoreset, "render_mode": render_mode, "path_length": int(path_length)}
        self._started = False
        # copy=False, as Gymnasium's vector environments offer it: every step returns the same arrays,
        # overwritten in place (no array is created per step); keep a copy of what must outlive a step.
        self._world = self._open()  # an unknown autoreset is refused here (ValueError)
        self.num_envs = self._world.num_envs
        self.description = self._world.describe()
        d = self.description
        self.single_action_space = spaces.discrete(d["actions"])
        self.action_space = spaces.multi_discrete([d["actions"]] * self.num_envs)
        self.single_observation_space = observation_space(d, observation)
        if observation == "position":
            width = self.single_observation_space.shape[0]  # x, y, vx, vy (and a differential drive's theta)
            low = np.broadcast_to(self.single_observation_space.low, (self.num_envs, width))
            high = np.broadcast_to(self.single_observation_space.high, (self.num_envs, width))
            self.observation_space = spaces.box(low, high)
        else:
            self.observation_space = spaces.multi_discrete([self.single_observation_space.n] * self.num_envs)
        if autoreset == "same_step":  # infos["final_obs"] holds the observation that ended an episode
            self.metadata = {**self.metadata, "autoreset_mode": _SAME_STEP}
        self.render_mode = render_mode
        # render_mode only: each robot's recent path, drawn as CfqEnv draws one, on a floor drawn once.
        self._paths = [collections.deque(maxlen=int(path_length)) for _ in range(self.num_envs)]
        self._cells = self._floor = None
        self.spec = None
        self.closed = False

    def _open(self):
        o = self._options
        return _cfq.VectorWorld(self.scenario, o["num_envs"], o["threads"], self.observation, o["copy"],
                                o["autoreset"])

    def reset(self, *, seed=None, options=None):
        """Environment i starts from seed + i when a seed is given; seed may also be a list of num_envs seeds,
        one per environment, None entries continuing (or, on the first reset, starting from entropy)."""
        # One reference to the environments for the whole call: close() from another thread may drop
        # self._world meanwhile (issue 32, as in env.py).
        world = self._world
        if world is None:  # closed: reopened
            world = self._world = self._open()
            self.closed = False
        if isinstance(seed, (list, tuple, np.ndarray)):
            if len(seed) != self.num_envs:
                raise ValueError(f"a list of seeds must hold num_envs ({self.num_envs}) entries, got {len(seed)}")
            seeds = [checked_seed(s.item() if isinstance(s, np.generic) else s) for s in seed]
            if not self._started:
                seeds = [entropy_seed() if s is None else s for s in seeds]
            self._started = True
            return self._recorded(world, world.reset_each(seeds), every=True)
        seed = checked_seed(seed)
        if seed is not None and seed + self.num_envs - 1 >= 2**64:
            raise ValueError(f"seed {seed} + i for {self.num_envs} environments passes 2**64: give a seed below "
                             f"{2**64 - self.num_envs + 1}")
        if seed is None and not self._started:
            seed = entropy_seed()  # unseeded: environments of their own, as Gymnasium seeds from entropy
        self._started = True
        return self._recorded(world, world.reset(seed), every=True)

    def step(self, actions):
        """One decision in every environment: (observations, rewards, terminations, truncations, infos)."""
        if not isinstance(actions, np.ndarray) or actions.dtype.kind not in "iu":
            actions = np.asarray(actions)
            if actions.dtype.kind not in "iu":
                raise ValueError(f"actions must be {self.num_envs} integers, got {actions.dtype}")
        world = self._world
        if not self._started or world is None:
            raise reset_needed("step() needs reset() first: before the first episodes and after close()")
        return self._recorded(world, world.step(actions))  # checks the shape and the range (ValueError)

    def render(self):
        """A frame per environment (Gymnasium's convention for vector environments: a tuple), drawn as CfqEnv's
        render() draws one; None without render_mode="rgb_array"."""
        if self.render_mode != "rgb_array":
            return None
        world = self._world
        if world is None:
            raise closed_error("render() after close(): reset() reopens the environments")
        if not self._started:
            raise reset_needed("render() needs reset() first: there is no robot to draw before it")
        if self._floor is None:
            self._cells = world.cells()
            self._floor = floor(self.description, self._cells)
        positions, headings = world.poses()
        differential = self.description["drive"] == "differential"
        return tuple(draw(self.description, self._cells, list(self._paths[i]), positions[i], background=self._floor,
                          heading=float(headings[i]) if differential else None) for i in range(self.num_envs))

    def _recorded(self, world, outcome, every=False):
        """The outcome of a reset or step, its positions added to the paths render() draws (render_mode only)."""
        if self.render_mode is None:
            return outcome
        positions, _ = world.poses()
        info = outcome[-1]
        for i, path in enumerate(self._paths):
            if every or info["reset"][i]:
                path.clear()
            path.append(tuple(positions[i]))
        return outcome

    def close(self):
        """Releases the environments; a later reset() builds them again."""
        self._world = None
        self._started = False
        self.closed = True

    # A copy (pickle, copy.deepcopy) is the same scenario and options with environments of its own, not
    # reset (docs/python.md).
    def __getstate__(self):
        return {"scenario": self.scenario.to_yaml(), "observation": self.observation, **self._options}

    def __setstate__(self, state):
        self.__init__(scenario_from_yaml(state["scenario"]), state["num_envs"], observation=state["observation"],
                      threads=state["threads"], copy=state["copy"], autoreset=state.get("autoreset", "next_step"),
                      render_mode=state.get("render_mode"), path_length=state.get("path_length", 200))

    @property
    def unwrapped(self):
        return self



def make_vec_env(path, num_envs, variant=None, overrides=None, observation="position", threads=None, copy=True,
                 autoreset="next_step", render_mode=None):
    """num_envs environments of scenario file `path`, stepped over `threads` C++ threads (None: the default, one,
    which holds its speed on a loaded machine; 0 = all cores; docs/python.md measures them).
    copy=False returns the same arrays at every step, overwritten in place (Gymnasium's `copy` option).
    autoreset="same_step" starts the next episode in the step that ends one, its last observation in
    infos["final_obs"] and the ended step's info in infos["final_info"] where infos["_final_obs"] is set
    (Gymnasium's SAME_STEP). render_mode="rgb_array": render() gives a frame per environment."""
    return CfqVectorEnv(load_scenario(path, variant, overrides), num_envs, observation=observation, threads=threads,
                        copy=copy, autoreset=autoreset, render_mode=render_mode)
