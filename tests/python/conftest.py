"""Shared fixtures of the Python tests (run by CTest with PYTHONPATH at BUILD/python)."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("CFQ_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("CFQ_BINARY_DIR", SOURCE / "build"))
HOUSE = SOURCE / "scenarios" / "house" / "base.yaml"
try:  # Gymnasium's errors when it is importable (they are not RuntimeErrors), else cfq raises RuntimeError
    from gymnasium.error import ClosedEnvironmentError as CLOSED, ResetNeeded as RESET_NEEDED
except ImportError:
    RESET_NEEDED = CLOSED = RuntimeError
# The grid world of the house, with a short episode cap so that truncation is reached.
GRID = {"physics.backend": "grid"}


@pytest.fixture
def house():
    return str(HOUSE)
