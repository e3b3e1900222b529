"""cfq from Python: the Box2D and grid worlds of cfq's scenarios as Gymnasium environments, vector
environments stepped in C++, and cfq's experiments, flows and optima as numpy arrays (docs/python.md)."""

from . import _cfq
from .agent import Agent
from .env import CfqEnv, load_scenario, make_env
from .vector import CfqVectorEnv, make_vec_env
from .experiment import exact_flow, optimum, run, tables

try:  # pragma: no cover - which branch runs depends on the machine
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None
if _gymnasium is not None and hasattr(_gymnasium, "register"):
    from .registration import register_envs as _register_envs
    _register_envs(_gymnasium)

__all__ = ["Agent", "CfqEnv", "CfqVectorEnv", "exact_flow", "load_scenario", "make_env", "make_vec_env", "optimum", "run", "tables"]
