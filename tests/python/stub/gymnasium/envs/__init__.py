"""Stand-in gymnasium.envs."""

from . import registration  # noqa: F401
