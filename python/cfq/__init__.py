"""cfq from Python: the Box2D and grid worlds of cfq's scenarios as Gymnasium environments, vector
environments stepped in C++, and cfq's experiments, flows and optima as numpy arrays (docs/python.md)."""

from . import _cfq
from .agent import Agent
from .env import CfqEnv, load_scenario, make_env
from .vector import CfqVectorEnv, make_vec_env
from .experiment import exact_flow, optimum, run, tables

__all__ = ["Agent", "CfqEnv", "CfqVectorEnv", "exact_flow", "load_scenario", "make_env", "make_vec_env", "optimum", "run", "tables"]
