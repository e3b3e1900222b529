"""A minimal stand-in for the gymnasium package, so that the tests can check that cfq's environments use
gymnasium's Env and spaces when gymnasium is importable (Debian 12 has no gymnasium package)."""

import numpy as np

from . import envs, error, spaces, vector, wrappers  # noqa: F401
from .envs.registration import make, make_vec, register, spec  # noqa: F401


class Env:
    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random = np.random.default_rng(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass
