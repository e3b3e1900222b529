"""The protocol of a learner written in Python, run by cfq's own runner (cfq.run(..., agent=MyAgent)) on the
same worlds, with the same seeds and outputs as cfq's learners. Subclass Agent, or write any class with these
methods; cfq makes one instance per run."""


class Agent:
    """A learner cfq's runner can run.

    observation: what act() and learn() receive: "position" (float32 [x, y, vx, vy]), "cell" (the S cell) or
    "macro" (the macro-state).
    """

    observation = "position"

    def __init__(self, spec, rng):
        """spec: the task, a dict with variant, run, backend, actions (|A|), states (|S|), macro_states (|M|),
        gamma (per time unit), time_unit, alpha and epsilon ((initial, decay) of the scenario's schedules),
        episodes, max_steps. rng: a numpy Generator seeded from the run's seed: draw every random number
        from it, so that a run is reproduced exactly."""
        self.spec = spec
        self.rng = rng

    def start_episode(self, observation, info, learning, episode):
        """A new episode begins at `observation`. learning: False for the greedy episodes of the traces
        (episode is then -1), else the 0-based learning episode (the schedules' index)."""

    def act(self, observation, info):
        """The action to take, an integer in [0, spec["actions"])."""
        raise NotImplementedError

    def learn(self, observation, action, reward, next_observation, terminated, truncated, info):
        """One step's outcome, in learning episodes only. info: cell, macro_state, patch, tau, discount
        (gamma^(tau / time_unit), for bootstrapping), collided, contacts, restarted, time."""
