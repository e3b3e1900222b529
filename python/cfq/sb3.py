"""Stable-Baselines3's VecEnv over cfq's C++ vector environment: `PPO("MlpPolicy", cfq.sb3.make_vec_env(...))`.

Imported only when Stable-Baselines3 is (`import cfq.sb3`; `import cfq` never imports it). The environments are
stepped in C++ in one call, as cfq.make_vec_env does, with SB3's own conventions: SAME_STEP autoreset (the step
that ends an episode returns the next episode's first observation, the last one in
infos[i]["terminal_observation"]), `dones` = terminated or truncated, infos[i]["TimeLimit.truncated"] at every
step (true on a truncation), seeds from VecEnv.seed() used at the next reset. infos[i] holds cfq's keys of the
step (cell, macro_state, patch, tau, discount, time, collided, contacts, restarted: at an ended episode the
ended step's), reset_infos[i] those of environment i's latest reset, as SB3's DummyVecEnv over cfq.make_env
gives them (docs/python.md)."""

import contextlib

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from .env import load_scenario
from .vector import CfqVectorEnv

# cfq's info keys, as CfqEnv's step and reset give them.
INFO_KEYS = ("cell", "macro_state", "patch", "tau", "discount", "collided", "contacts", "restarted", "time")


def per_environment(info, keys=INFO_KEYS):
    """A dict of arrays (a vector environment's info) as one dict of Python values per environment."""
    columns = [info[k].tolist() for k in keys]
    return [dict(zip(keys, values)) for values in zip(*columns)]


class CfqSb3VecEnv(VecEnv):
    def __init__(self, scenario, num_envs, observation="position", threads=None, render_mode=None):
        self._vector = CfqVectorEnv(scenario, num_envs, observation=observation, threads=threads, copy=True,
                                    autoreset="same_step", render_mode=render_mode)
        self._actions = None
        super().__init__(self._vector.num_envs, self._vector.single_observation_space,
                         self._vector.single_action_space)

    def reset(self):
        seeds = list(self._seeds)
        obs, info = self._vector.reset(seed=seeds if any(s is not None for s in seeds) else None)
        self.reset_infos = per_environment(info)
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions):
        self._actions = np.asarray(actions).reshape(self.num_envs)

    def step_wait(self):
        if self._actions is None:
            raise RuntimeError("step_wait() needs step_async(actions) first")
        obs, rewards, terminated, truncated, info = self._vector.step(self._actions)
        self._actions = None
        dones = terminated | truncated
        infos = per_environment(info)
        for entry, cut in zip(infos, (truncated & ~terminated).tolist()):
            entry["TimeLimit.truncated"] = cut  # on every step, as DummyVecEnv sets it
        ended = np.flatnonzero(dones)
        if len(ended):
            # The entries of ended episodes hold the new episode's first info (SAME_STEP): it becomes reset_infos,
            # the ended step's own info (final_info) the step's, as DummyVecEnv gives them.
            final = per_environment(info["final_info"])
            for i in ended:
                final[i]["TimeLimit.truncated"] = infos[i].pop("TimeLimit.truncated")
                self.reset_infos[i] = infos[i]
                infos[i] = final[i]
                infos[i]["terminal_observation"] = info["final_obs"][i]
        return obs, rewards.astype(np.float32), dones, infos

    def close(self):
        self._vector.close()

    def get_images(self):
        """A frame per environment with render_mode="rgb_array" (what SB3's render() tiles), else Nones."""
        frames = self._vector.render()
        return list(frames) if frames is not None else [None] * self.num_envs

    # The environments live in C++, one object for all of them: attributes are the vector's, the same for
    # every index; there are no per-environment Python objects to call methods on or wrap.
    def get_attr(self, attr_name, indices=None):
        value = getattr(self._vector, attr_name)
        return [value] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None):
        if len(self._get_indices(indices)) != self.num_envs:
            raise ValueError("cfq's environments share one C++ vector: set an attribute for all of them")
        setattr(self._vector, attr_name, value)

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        raise AttributeError(f"cfq's environments are C++ objects without Python methods ({method_name!r}): "
                             "use cfq.make_env for one environment's methods")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))


def make_vec_env(path, num_envs, variant=None, overrides=None, observation="position", threads=None,
                 render_mode=None):
    """num_envs environments of scenario file `path` as a Stable-Baselines3 VecEnv; render_mode="rgb_array"
    gives get_images() and SB3's render() their frames."""
    return CfqSb3VecEnv(load_scenario(path, variant, overrides), num_envs, observation=observation,
                        threads=threads, render_mode=render_mode)


@contextlib.contextmanager
def trusted_torch_load():
    """`with cfq.sb3.trusted_torch_load(): PPO.load(path)`: SB3 2.9 reads a saved model's .pth files with
    torch.load(weights_only=True), whose unpickler in Debian's torch 1.13 cannot read an optimiser's state
    ("Unsupported operand 71", a float). Inside this block torch.load runs with weights_only=False, which
    unpickles arbitrary objects: use it for files you trust (your own saves) only. Newer torch is left as it is."""
    import torch

    if int(torch.__version__.split(".")[0]) >= 2:
        yield
        return
    original = torch.load
    torch.load = lambda *args, **kwargs: original(*args, **{**kwargs, "weights_only": False})
    try:
        yield
    finally:
        torch.load = original
