"""A stand-in for gymnasium.envs.registration: the parts cfq's registration and its tests use, with
Gymnasium's behaviour for them (an entry point "module:function" called with the spec's kwargs updated by
make's, env.spec set, max_episode_steps kept on the spec)."""

import dataclasses
import importlib


@dataclasses.dataclass
class EnvSpec:
    id: str
    entry_point: str
    kwargs: dict = dataclasses.field(default_factory=dict)
    max_episode_steps: int = None


registry = {}


def register(id, entry_point, kwargs=None, max_episode_steps=None):
    registry[id] = EnvSpec(id, entry_point, dict(kwargs or {}), max_episode_steps)


def _entry(spec):
    module, name = spec.entry_point.split(":")
    return getattr(importlib.import_module(module), name)


def spec(id):
    return registry[id]


def make(id, **kwargs):
    s = registry[id]
    env = _entry(s)(**{**s.kwargs, **kwargs})
    env.unwrapped.spec = s
    return env


def make_vec(id, num_envs=1, **kwargs):
    from gymnasium.vector import SyncVectorEnv

    return SyncVectorEnv([lambda: make(id, **kwargs) for _ in range(num_envs)])
