"""SAC whose *collection* can execute validated proposals; the SAC objective is untouched.

Only ``_sample_action`` changes: SB3 asks it for the action to execute; we take the policy's (or the
warm-up's) action as usual and let the epsilon-greedy mixer replace it with a validated proposal.
The executed action is returned as ``(env_action, policy.scale_action(env_action))``, so the replay
buffer stores it as an ordinary transition and every update is plain SAC.

``train`` is SB3's ``SAC.train`` line for line with one saving: while the actor loss is
back-propagated through the critic, the critic's weights are frozen. SB3 computes their gradients
there and throws them away (the critic's ``zero_grad`` clears them before they are ever used), which
is ~2 of the ~18 network passes of an update; the target update and Adam run as foreach ops. The
parameters after every update are bit-identical to SB3's defaults (tested).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np
import torch as th
from stable_baselines3 import SAC
from torch.nn import functional as F

from prompted_explore.guidance.mixer import EpsilonGreedyMixer


class GuidedSAC(SAC):
    def __init__(self, *args, mixer: EpsilonGreedyMixer | None = None, **kwargs) -> None:
        # foreach Adam: the same arithmetic as torch's default CPU loop (bit-identical, tested), fewer calls
        policy_kwargs = dict(kwargs.pop("policy_kwargs", None) or {})
        policy_kwargs["optimizer_kwargs"] = {"foreach": True, **(policy_kwargs.get("optimizer_kwargs") or {})}
        super().__init__(*args, policy_kwargs=policy_kwargs, **kwargs)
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
            encode = _encoder(self.env, i)
            decision = self.mixer.act(self.num_timesteps, abstractions[i], actions[i], encode)
            self.last_epsilon = decision.epsilon
            self.action_sources[decision.source] += 1
            actions[i] = decision.action
        return actions, self.policy.scale_action(actions)

    def train(self, gradient_steps: int, batch_size: int = 64) -> None:
        self.policy.set_training_mode(True)
        optimizers = [self.actor.optimizer, self.critic.optimizer]
        if self.ent_coef_optimizer is not None:
            optimizers += [self.ent_coef_optimizer]
        self._update_learning_rate(optimizers)
        critic_params = list(self.critic.parameters())
        critic_target_params = list(self.critic_target.parameters())

        ent_coef_losses, ent_coefs, actor_losses, critic_losses = [], [], [], []
        for gradient_step in range(gradient_steps):
            replay_data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)
            discounts = getattr(replay_data, "discounts", None)
            discounts = self.gamma if discounts is None else discounts
            if self.use_sde:
                self.actor.reset_noise()

            actions_pi, log_prob = self.actor.action_log_prob(replay_data.observations)
            log_prob = log_prob.reshape(-1, 1)

            # entropy temperature (alpha)
            ent_coef_loss = None
            if self.ent_coef_optimizer is not None and self.log_ent_coef is not None:
                ent_coef = th.exp(self.log_ent_coef.detach())
                ent_coef_loss = -(self.log_ent_coef * (log_prob + self.target_entropy).detach()).mean()
                ent_coef_losses.append(ent_coef_loss.item())
            else:
                ent_coef = self.ent_coef_tensor
            ent_coefs.append(ent_coef.item())
            if ent_coef_loss is not None and self.ent_coef_optimizer is not None:
                _descend(self.ent_coef_optimizer, ent_coef_loss)

            # critic: soft Bellman target from the target critics
            with th.no_grad():
                next_actions, next_log_prob = self.actor.action_log_prob(replay_data.next_observations)
                next_q_values = th.cat(self.critic_target(replay_data.next_observations, next_actions), dim=1)
                next_q_values, _ = th.min(next_q_values, dim=1, keepdim=True)
                next_q_values = next_q_values - ent_coef * next_log_prob.reshape(-1, 1)
                target_q_values = replay_data.rewards + (1 - replay_data.dones) * discounts * next_q_values
            current_q_values = self.critic(replay_data.observations, replay_data.actions)
            critic_loss = 0.5 * sum(F.mse_loss(current_q, target_q_values) for current_q in current_q_values)
            critic_losses.append(critic_loss.item())
            _descend(self.critic.optimizer, critic_loss)

            # actor: gradients flow through the critic to the actions, not into the critic's weights
            with frozen(critic_params):
                q_values_pi = th.cat(self.critic(replay_data.observations, actions_pi), dim=1)
                min_qf_pi, _ = th.min(q_values_pi, dim=1, keepdim=True)
                actor_loss = (ent_coef * log_prob - min_qf_pi).mean()
                actor_losses.append(actor_loss.item())
                _descend(self.actor.optimizer, actor_loss)

            if gradient_step % self.target_update_interval == 0:
                polyak_update_(critic_params, critic_target_params, self.tau)
                polyak_update_(self.batch_norm_stats, self.batch_norm_stats_target, 1.0)

        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/ent_coef", np.mean(ent_coefs))
        self.logger.record("train/actor_loss", np.mean(actor_losses))
        self.logger.record("train/critic_loss", np.mean(critic_losses))
        if len(ent_coef_losses) > 0:
            self.logger.record("train/ent_coef_loss", np.mean(ent_coef_losses))


def _encoder(vec_env, index: int):
    """Proposal -> action in env ``index``'s action frame (PushGraspEnv.encode_primitive)."""
    return lambda prim, other: vec_env.env_method("encode_primitive", prim, other, indices=[index])[0]


def _descend(optimizer: th.optim.Optimizer, loss: th.Tensor) -> None:
    optimizer.zero_grad()
    loss.backward()
    optimizer.step()


@contextmanager
def frozen(params: list[th.Tensor]) -> Iterator[None]:
    """No gradients into ``params`` inside the block; trainable again afterwards, even after an error."""
    for param in params:
        param.requires_grad_(False)
    try:
        yield
    finally:
        for param in params:
            param.requires_grad_(True)


def polyak_update_(params: list[th.Tensor], target_params: list[th.Tensor], tau: float) -> None:
    """SB3's ``polyak_update`` (target <- (1 - tau) target + tau param, same two ops) on all tensors at once."""
    if len(params) != len(target_params):
        raise ValueError(f"{len(params)} parameters but {len(target_params)} target parameters")
    if not params:
        return
    with th.no_grad():
        targets = [t.data for t in target_params]
        th._foreach_mul_(targets, 1 - tau)
        th._foreach_add_(targets, [q.data for q in params], alpha=tau)
