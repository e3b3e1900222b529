"""Stable-Baselines3's VecEnv over cfq's C++ vector environment: `PPO("MlpPolicy", cfq.sb3.make_vec_env(...))`.

Imported only when Stable-Baselines3 is (`import cfq.sb3`; `import cfq` never imports it). The environments are
stepped in C++ in one call, as cfq.make_vec_env does, with SB3's own conventions: SAME_STEP autoreset (the step
that ends an episode returns the next episode's first observation, the last one in
infos[i]["terminal_observation"]), `dones` = terminated or truncated, infos[i]["TimeLimit.truncated"] on a
truncation, seeds from VecEnv.seed() used at the next reset (docs/python.md)."""

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from .env import load_scenario
from .vector import CfqVectorEnv


class CfqSb3VecEnv(VecEnv):
    def __init__(self, scenario, num_envs, observation="position", threads=None):
        self._vector = CfqVectorEnv(scenario, num_envs, observation=observation, threads=threads, copy=True,
                                    autoreset="same_step")
        self._actions = None
        super().__init__(self._vector.num_envs, self._vector.single_observation_space,
                         self._vector.single_action_space)

    def reset(self):
        seeds = list(self._seeds)
        obs, _ = self._vector.reset(seed=seeds if any(s is not None for s in seeds) else None)
        self.reset_infos = [{} for _ in range(self.num_envs)]
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions):
        self._actions = np.asarray(actions).reshape(self.num_envs)

    def step_wait(self):
        if self._actions is None:
            raise RuntimeError("step_wait() needs step_async(actions) first")
        obs, rewards, terminated, truncated, info = self._vector.step(self._actions)
        self._actions = None
        dones = terminated | truncated
        infos = [{} for _ in range(self.num_envs)]
        final = info["final_obs"]
        for i in np.flatnonzero(dones):
            infos[i]["terminal_observation"] = final[i]
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, rewards.astype(np.float32), dones, infos

    def close(self):
        self._vector.close()

    # The environments live in C++, one object for all of them: attributes are the vector's, the same for
    # every index; there are no per-environment Python objects to call methods on or wrap.
    def get_attr(self, attr_name, indices=None):
        value = None if attr_name == "render_mode" else getattr(self._vector, attr_name)
        return [value] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None):
        if len(self._get_indices(indices)) != self.num_envs:
            raise ValueError("cfq's environments share one C++ vector: set an attribute for all of them")
        setattr(self._vector, attr_name, value)

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        raise AttributeError(f"cfq's environments are C++ objects without Python methods ({method_name!r}): "
                             "use cfq.make_env for one environment's methods")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))

    def get_images(self):
        return [None] * self.num_envs


def make_vec_env(path, num_envs, variant=None, overrides=None, observation="position", threads=None):
    """num_envs environments of scenario file `path` as a Stable-Baselines3 VecEnv."""
    return CfqSb3VecEnv(load_scenario(path, variant, overrides), num_envs, observation=observation,
                        threads=threads)
