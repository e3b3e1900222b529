"""A stand-in for gymnasium.envs.registration: the parts cfq's registration and its tests use, with
Gymnasium's behaviour for them (an entry point "module:function" called with the spec's kwargs updated by
make's, env.unwrapped.spec set, a TimeLimit when the spec or make gives max_episode_steps, make_vec through the
vector entry point unless a mode is asked for)."""

import dataclasses
import importlib


@dataclasses.dataclass
class EnvSpec:
    id: str
    entry_point: str
    kwargs: dict = dataclasses.field(default_factory=dict)
    max_episode_steps: int = None
    vector_entry_point: str = None


registry = {}


def register(id, entry_point, kwargs=None, max_episode_steps=None, vector_entry_point=None):
    registry[id] = EnvSpec(id, entry_point, dict(kwargs or {}), max_episode_steps, vector_entry_point)


def _load(entry_point):
    module, name = entry_point.split(":")
    return getattr(importlib.import_module(module), name)


def spec(id):
    return registry[id]


def make(id, max_episode_steps=None, **kwargs):
    from gymnasium.wrappers import TimeLimit

    s = registry[id]
    env = _load(s.entry_point)(**{**s.kwargs, **kwargs})
    env.unwrapped.spec = EnvSpec(s.id, s.entry_point, {**s.kwargs, **kwargs}, None, s.vector_entry_point)
    cap = max_episode_steps or s.max_episode_steps
    return TimeLimit(env, cap) if cap else env


def make_vec(id, num_envs=1, vectorization_mode=None, **kwargs):
    from gymnasium.vector import SyncVectorEnv

    s = registry[id]
    if vectorization_mode is None and s.vector_entry_point is not None:
        vectorization_mode = "vector_entry_point"
    if vectorization_mode == "vector_entry_point":
        return _load(s.vector_entry_point)(num_envs=num_envs, **{**s.kwargs, **kwargs})
    return SyncVectorEnv([lambda: make(id, **kwargs) for _ in range(num_envs)])
