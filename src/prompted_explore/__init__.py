"""prompted-explore: training-time-only LLM proposals for pushing-grasping policies."""

# First, before numpy or torch load: one numeric code path on every x86-64 CPU (cpu_pin).
from prompted_explore.core import cpu_pin

cpu_pin.apply()

import gymnasium as gym  # noqa: E402

__version__ = "0.1.0"

if "PushGrasp-v0" not in gym.registry:
    gym.register(id="PushGrasp-v0", entry_point="prompted_explore.envs.env:PushGraspEnv")
