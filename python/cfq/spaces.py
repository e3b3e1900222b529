"""The spaces of cfq's environments: Gymnasium's when the gymnasium package is importable, else these
stand-ins with the same attributes and methods (n, start, low, high, shape, dtype, sample, contains, seed).
Debian 12 has no gymnasium package, so the stand-ins are what a plain Debian machine uses."""

import numpy as np

try:  # pragma: no cover - which branch runs depends on the machine
    import gymnasium.spaces as _gym_spaces
except ImportError:
    _gym_spaces = None


class Space:
    """The part of gymnasium.spaces.Space that cfq uses: a shape, a dtype and a seedable generator."""

    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._np_random = np.random.default_rng(seed)

    @property
    def np_random(self):
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]


class Discrete(Space):
    """{start, ..., start + n - 1}."""

    def __init__(self, n, seed=None, start=0):
        if int(n) < 1:
            raise ValueError(f"Discrete needs n >= 1, got {n}")
        super().__init__((), np.int64, seed)
        self.n = np.int64(n)
        self.start = np.int64(start)

    def sample(self, mask=None):
        return np.int64(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)):
            value = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            value = int(x)
        else:
            return False
        return int(self.start) <= value < int(self.start + self.n)

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class MultiDiscrete(Space):
    """A vector of Discrete(nvec[i]) values (a vector environment's batched discrete observations)."""

    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=dtype)
        super().__init__(self.nvec.shape, dtype, seed)

    def sample(self, mask=None):
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and np.issubdtype(x.dtype, np.integer) and bool(np.all((0 <= x) & (x < self.nvec)))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"


class Box(Space):
    """A box [low, high] of the given shape; infinite bounds allowed."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box needs low <= high")

    def sample(self, mask=None):
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        bounded = np.isfinite(low) & np.isfinite(high)
        value = self.np_random.normal(size=self.shape)
        uniform = self.np_random.uniform(np.where(bounded, low, 0.0), np.where(bounded, high, 1.0))
        value = np.where(bounded, uniform, value)
        value = np.where(np.isfinite(low) & ~np.isfinite(high), low + self.np_random.exponential(size=self.shape), value)
        value = np.where(~np.isfinite(low) & np.isfinite(high), high - self.np_random.exponential(size=self.shape), value)
        return value.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, casting="same_kind")
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def discrete(n):
    return _gym_spaces.Discrete(int(n)) if _gym_spaces else Discrete(n)


def multi_discrete(nvec):
    return _gym_spaces.MultiDiscrete(np.asarray(nvec, dtype=np.int64)) if _gym_spaces else MultiDiscrete(nvec)


def box(low, high, dtype=np.float32):
    low, high = np.asarray(low, dtype=dtype), np.asarray(high, dtype=dtype)
    return _gym_spaces.Box(low, high, dtype=dtype) if _gym_spaces else Box(low, high, dtype=dtype)
