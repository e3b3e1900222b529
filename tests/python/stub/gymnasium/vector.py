"""Stand-in gymnasium.vector."""

import enum


class AutoresetMode(enum.Enum):
    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class VectorEnv:
    pass


class SyncVectorEnv(VectorEnv):
    """The stand-in's vector of single environments: what make_vec returns."""

    def __init__(self, env_fns):
        self.envs = [fn() for fn in env_fns]
        self.num_envs = len(self.envs)
