"""Stand-in of Stable-Baselines3 for cfq's tests: only the VecEnv interface cfq.sb3 builds on."""
