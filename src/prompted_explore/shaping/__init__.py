"""Training-only reward shaping (evaluation always uses the unshaped task reward)."""

from prompted_explore.shaping.push_first import PushFirstConfig, PushFirstShaping, shaped_reward

__all__ = ["PushFirstConfig", "PushFirstShaping", "shaped_reward"]
