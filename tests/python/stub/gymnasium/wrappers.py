"""Stand-in gymnasium.wrappers: TimeLimit, as Gymnasium's (truncates at the cap, its spec carries the cap)."""

import copy


class TimeLimit:
    def __init__(self, env, max_episode_steps):
        self.env = env
        self._max_episode_steps = max_episode_steps
        self._elapsed_steps = None

    def reset(self, **kwargs):
        self._elapsed_steps = 0
        return self.env.reset(**kwargs)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._elapsed_steps += 1
        return obs, reward, terminated, truncated or self._elapsed_steps >= self._max_episode_steps, info

    @property
    def spec(self):
        s = copy.deepcopy(self.env.spec)
        s.max_episode_steps = self._max_episode_steps
        return s

    @property
    def unwrapped(self):
        return self.env.unwrapped

    def __getattr__(self, name):
        return getattr(self.env, name)
