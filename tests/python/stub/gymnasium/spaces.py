"""Stand-in gymnasium.spaces: marked classes with the constructor signatures cfq uses."""

import numpy as np


class Discrete:
    stub = True

    def __init__(self, n, seed=None, start=0):
        self.n, self.start, self.shape, self.dtype = np.int64(n), np.int64(start), (), np.dtype(np.int64)

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and not isinstance(x, bool) and self.start <= x < self.start + self.n

    def sample(self):
        return np.int64(np.random.default_rng().integers(self.n))


class MultiDiscrete:
    stub = True

    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec)
        self.shape = self.nvec.shape

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all((0 <= x) & (x < self.nvec)))


class Box:
    stub = True

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.low, self.high, self.dtype = np.asarray(low, dtype), np.asarray(high, dtype), np.dtype(dtype)
        self.shape = self.low.shape

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all((x >= self.low) & (x <= self.high)))
