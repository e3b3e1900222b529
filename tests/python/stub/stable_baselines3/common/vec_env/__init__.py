"""Stand-in of stable_baselines3.common.vec_env.VecEnv (SB3 2.x, base_vec_env.py): the constructor, the seed
and option bookkeeping, step = step_async + step_wait, the abstract methods a subclass must define."""

import abc

import numpy as np


class VecEnv(abc.ABC):
    def __init__(self, num_envs, observation_space, action_space):
        self.num_envs = num_envs
        self.observation_space = observation_space
        self.action_space = action_space
        self.reset_infos = [{} for _ in range(num_envs)]
        self._seeds = [None for _ in range(num_envs)]
        self._options = [{} for _ in range(num_envs)]
        try:
            render_modes = self.get_attr("render_mode")
        except AttributeError:
            render_modes = [None for _ in range(num_envs)]
        assert all(mode == render_modes[0] for mode in render_modes)
        self.render_mode = render_modes[0]
        self.metadata = {"render_modes": []}

    def _reset_seeds(self):
        self._seeds = [None for _ in range(self.num_envs)]

    def _reset_options(self):
        self._options = [{} for _ in range(self.num_envs)]

    @abc.abstractmethod
    def reset(self):
        ...

    @abc.abstractmethod
    def step_async(self, actions):
        ...

    @abc.abstractmethod
    def step_wait(self):
        ...

    @abc.abstractmethod
    def close(self):
        ...

    @abc.abstractmethod
    def get_attr(self, attr_name, indices=None):
        ...

    @abc.abstractmethod
    def set_attr(self, attr_name, value, indices=None):
        ...

    @abc.abstractmethod
    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        ...

    @abc.abstractmethod
    def env_is_wrapped(self, wrapper_class, indices=None):
        ...

    def step(self, actions):
        self.step_async(actions)
        return self.step_wait()

    def get_images(self):
        raise NotImplementedError

    def seed(self, seed=None):
        if seed is None:
            seed = int(np.random.randint(0, 2**32 - 1, dtype=np.uint32))
        self._seeds = [seed + idx for idx in range(self.num_envs)]
        return self._seeds

    def set_options(self, options=None):
        self._options = (options if isinstance(options, list) else [options] * self.num_envs) if options else \
            [{} for _ in range(self.num_envs)]

    @property
    def unwrapped(self):
        return self

    def _get_indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices
