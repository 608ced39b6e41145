"""prompted-explore: training-time-only LLM proposals for pushing-grasping policies."""

import gymnasium as gym

__version__ = "0.1.0"

if "PushGrasp-v0" not in gym.registry:
    gym.register(id="PushGrasp-v0", entry_point="prompted_explore.envs.env:PushGraspEnv")
