"""SAC whose *collection* can execute validated proposals; the SAC objective is untouched.

Only ``_sample_action`` changes: SB3 asks it for the action to execute; we take the policy's (or the
warm-up's) action as usual and let the epsilon-greedy mixer replace it with a validated proposal.
The executed action is returned as ``(env_action, policy.scale_action(env_action))``, so the replay
buffer stores it as an ordinary transition and every update is plain SAC.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from stable_baselines3 import SAC

from prompted_explore.guidance.mixer import EpsilonGreedyMixer


class GuidedSAC(SAC):
    def __init__(self, *args, mixer: EpsilonGreedyMixer | None = None, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.mixer = mixer
        self.action_sources: Counter = Counter()
        self.last_epsilon = 0.0

    def _excluded_save_params(self) -> list[str]:
        # the mixer holds the proposer (files, a model, sockets): it is run state, not the policy
        return [*super()._excluded_save_params(), "mixer"]

    def _sample_action(self, learning_starts: int, action_noise=None, n_envs: int = 1):
        action, buffer_action = super()._sample_action(learning_starts, action_noise, n_envs)
        if self.mixer is None or self.mixer.schedule(self.num_timesteps) <= 0.0:
            self.action_sources["policy"] += n_envs  # past T_guide the proposer is never called
            return action, buffer_action
        abstractions = self.env.env_method("scene_abstraction")
        actions = np.array(action, copy=True)
        for i in range(n_envs):
            decision = self.mixer.act(self.num_timesteps, abstractions[i], actions[i])
            self.last_epsilon = decision.epsilon
            self.action_sources[decision.source] += 1
            actions[i] = decision.action
        return actions, self.policy.scale_action(actions)
