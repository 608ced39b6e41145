"""PPO high-level gate (Sec. III-G): a Discrete(2) policy picks push (0) or grasp (1); a pretrained
SAC low-level controller fills in the chosen primitive's parameters.

Gate reward:  r~_t = r_task + k_prog * (gamma * Phi(s') - Phi(s)) - k_grasp * 1{grasp} - lambda_t * 1{grasp}

Phi(s) is the progress potential: the room of the target's best closing axis (min over the axis'
two sides of the free gap) divided by the room a finger needs, capped at 1 — 1 once some direct
grasp can close, 0 while the target is boxed in; 0 when the target is gone. The shaping term is
potential-based with the learner's own gamma, so it leaves the optimal gate unchanged.
lambda_t is a Lagrange multiplier on the grasp rate, updated by dual ascent after every episode:
lambda <- max(0, lambda + dual_lr * (episode grasp rate - target)). The target is
``target_grasp_rate``, or — when that is None (the default of conf/gate/ppo.yaml) — the rate at which
the low level itself would have grasped in the episode's states: the gate may then not grasp more
often than the controller it sits on, and the constraint never asks for pushes the task does not need.
A fixed target below a good low level's own rate does: measured over the no-LLM SAC + shaping low
levels (docs/calibration.md#the-ppo-gate), a target of 0.9 under a low level that grasps at 0.97 grew
lambda without bound and cost 5.5 points; 0.5 (``gate=ppo_uniform``) held the gates at a rate of 0.5.

During the guidance window the low-level parameters can still come from a validated proposal of
the chosen primitive (epsilon-greedy, as for SAC).

The gate starts from the low level's own mode (``mode_prior``). A freshly initialised PPO policy is
uniform over {push, grasp}; placed over a SAC low level that already succeeds 93-97 % of the time
with its own mode output, such a gate overrides that output at random and, deterministic, picks
whichever mode its untrained net slightly prefers: measured at paper scale (docs/training.md), success
fell from 0.93 to 0.03 within 1,000 gate steps and 9,000 PPO steps did not win it back. With
``mode_prior = p`` the gate sees the low level's mode m(s) in {-1 (push), +1 (grasp)} as one more
observation feature, and the logit of each choice gets a learnable term initialised to
+-logit(p)/2 * m(s): the untrained gate picks the low level's mode with probability p (argmax: always),
so PPO improves a working policy instead of rediscovering it — a residual over the low level's mode
(residual policy learning, Silver et al. 2018; a behaviour prior, as in KL-regularised RL). It is still
the paper's categorical pi(c|s); ``mode_prior = None`` is the uniform start of the first setting
(``gate=ppo_uniform``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gymnasium as gym
import numpy as np
import torch as th
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import MlpExtractor

from prompted_explore.envs.primitive_schema import GRASP_SLICE, PUSH_SLICE


@dataclass(frozen=True)
class GateConfig:
    """The gate's reward terms and start: the one spec of the gate group, whose Hydra schema
    (run.config_schema) is these fields plus the group's own (name, enabled, the low level). No defaults:
    the values live once, in conf/gate/ppo.yaml. The discount is not a gate term but the learner's
    (``GateEnv(gamma=algo.gamma)``)."""

    k_prog: float
    k_grasp: float
    target_grasp_rate: float | None  # None: the low level's own rate in the episode's states
    dual_lr: float
    lambda_init: float
    clearance: float  # room a finger needs beside the target (m), normalises Phi
    mode_prior: float | None  # P(untrained gate picks the low level's mode); None: uniform start

    def __post_init__(self) -> None:
        if self.mode_prior is not None and not 0.5 <= self.mode_prior < 1.0:
            raise ValueError(f"gate.mode_prior must lie in [0.5, 1) or be null, got {self.mode_prior}")


def progress_potential(abstraction: dict, clearance: float) -> float:
    t = abstraction.get("target")
    if t is None:
        return 0.0
    g = [s["gap"] for s in t["sides"]]
    room = max(min(g[0], g[2]), min(g[1], g[3]))
    return float(min(1.0, room / clearance))


class DualGraspRate:
    """lambda_t by projected dual ascent on (grasp rate - target); a ``target`` of None takes the
    target of each update from its caller (the low level's own rate)."""

    def __init__(self, target: float | None, lr: float, init: float = 0.0) -> None:
        if target is not None and not 0.0 <= target <= 1.0:
            raise ValueError("target grasp rate must lie in [0, 1] or be null (the low level's own rate)")
        self.target, self.lr, self.value = target, lr, init

    def update(self, grasp_rate: float, own_rate: float | None = None) -> float:
        target = self.target if self.target is not None else own_rate
        if target is None:
            raise ValueError("a relative grasp-rate target needs the low level's own rate")
        self.value = max(0.0, self.value + self.lr * (grasp_rate - target))
        return self.value


def low_level_proposal(low_level, obs: np.ndarray) -> tuple[np.ndarray, float]:
    """The low level's deterministic action for ``obs`` and its mode m in {-1 push, +1 grasp}
    (the env grasps when u = (a0 + 1) / 2 >= 0.5, i.e. a0 >= 0)."""
    a, _ = low_level.predict(obs, deterministic=True)
    a = np.array(a, dtype=np.float32).reshape(-1)
    return a, 1.0 if a[0] >= 0.0 else -1.0


def with_mode(obs: np.ndarray, mode: float) -> np.ndarray:
    """The gate's observation under ``mode_prior``: the env's plus the low level's mode."""
    return np.append(np.asarray(obs, dtype=np.float32), np.float32(mode))


class ModeFeatureExtractor(MlpExtractor):
    """SB3's MLP extractor whose actor latent also carries the last observation feature (the low
    level's mode), so the action net can add the prior term ``w * m(s)`` to each choice's logit."""

    def __init__(self, feature_dim: int, net_arch, activation_fn, device) -> None:
        super().__init__(feature_dim, net_arch=net_arch, activation_fn=activation_fn, device=device)
        self.latent_dim_pi += 1

    def forward_actor(self, features: th.Tensor) -> th.Tensor:
        return th.cat([self.policy_net(features), features[:, -1:]], dim=1)


class ModePriorPolicy(ActorCriticPolicy):
    """PPO's categorical actor-critic with the mode prior: logits = f(s) + w * m(s), w initialised to
    (-logit(p)/2, +logit(p)/2) for (push, grasp) and trained with the rest (the gate may learn to trust
    the low level's mode more or less); f's output layer starts near 0 (SB3's gain 0.01)."""

    def __init__(self, *args, mode_prior: float = 0.9, **kwargs) -> None:
        self.mode_prior = float(mode_prior)
        super().__init__(*args, **kwargs)

    def _build_mlp_extractor(self) -> None:
        self.mlp_extractor = ModeFeatureExtractor(self.features_dim, self.net_arch, self.activation_fn, self.device)

    def _build(self, lr_schedule) -> None:
        super()._build(lr_schedule)
        half = 0.5 * math.log(self.mode_prior / (1.0 - self.mode_prior))
        with th.no_grad():
            self.action_net.weight[:, -1] = th.tensor([-half, half])


class GateEnv(gym.Wrapper):
    """Turns PushGrasp-v0 into the gate's MDP: actions {0: push, 1: grasp}, the gate reward above.
    Under ``mode_prior`` its observation ends with the low level's mode for that observation; ``gamma`` is
    the PPO learner's discount, which the potential-based progress term must use to leave the optimal gate
    unchanged."""

    def __init__(self, env: gym.Env, low_level, config: GateConfig, gamma: float, mixer=None) -> None:
        super().__init__(env)
        self.low_level = low_level
        self.cfg = config
        self.gamma = gamma
        self.mixer = mixer
        self.dual = DualGraspRate(self.cfg.target_grasp_rate, self.cfg.dual_lr, self.cfg.lambda_init)
        self.action_space = gym.spaces.Discrete(2)
        if self.cfg.mode_prior is not None:
            box = env.observation_space
            self.observation_space = gym.spaces.Box(np.append(box.low, -1.0).astype(np.float32),
                                                    np.append(box.high, 1.0).astype(np.float32), dtype=np.float32)
        self.t = 0  # env steps, for the guidance schedule
        self._obs = None
        self._proposal: tuple[np.ndarray, float] | None = None  # the low level's answer for self._obs
        self._phi = 0.0
        self._ep_grasps = 0
        self._ep_low_grasps = 0  # states of the episode in which the low level itself would grasp
        self._ep_steps = 0
        self.sources = {"llm": 0, "policy": 0}

    def state(self) -> dict:
        """What a checkpoint keeps: the dual variable, the guidance clock and the source counters."""
        return {"lambda": self.dual.value, "t": self.t, "sources": dict(self.sources)}

    def load_state(self, state: dict) -> None:
        self.dual.value, self.t = float(state["lambda"]), int(state["t"])
        self.sources.update(state["sources"])

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        """Remember ``obs`` and the low level's answer to it (asked once: the gate's step reuses it)."""
        self._obs, self._proposal = obs, low_level_proposal(self.low_level, obs)
        return obs if self.cfg.mode_prior is None else with_mode(obs, self._proposal[1])

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._phi = progress_potential(info["abstraction"], self.cfg.clearance)
        self._ep_grasps = self._ep_low_grasps = self._ep_steps = 0
        return self._observe(obs), info

    def low_level_action(self, choice: int) -> np.ndarray:
        a = self._proposal[0].copy()  # the low level's answer to the last observation (reset/step)
        a[0] = 1.0 if choice == 1 else -1.0  # the gate decides the mode; SAC the parameters
        if self.mixer is not None and self.mixer.schedule(self.t) > 0:
            base = self.env.unwrapped
            decision = self.mixer.act(self.t, base.scene_abstraction(), a, base.encode_primitive)
            want = "grasp" if choice == 1 else "push"
            prim = getattr(decision.proposal, "primitive", None)
            if decision.source == "llm" and prim is not None and prim.name == want:
                head = GRASP_SLICE if choice == 1 else PUSH_SLICE
                a[head] = decision.action[head]
                self.sources["llm"] += 1
                return a
        self.sources["policy"] += 1
        return a

    def step(self, choice):
        choice = int(choice)
        self._ep_low_grasps += int(self._proposal[1] > 0)
        obs, _, terminated, truncated, info = self.env.step(self.low_level_action(choice))
        self.t += 1
        r_task = self.env.unwrapped.cfg.task.success_reward if info["success"] else 0.0
        phi_next = 0.0 if terminated else progress_potential(info["abstraction"], self.cfg.clearance)
        grasp = 1.0 if choice == 1 else 0.0
        lam = self.dual.value
        reward = r_task + self.cfg.k_prog * (self.gamma * phi_next - self._phi) - (self.cfg.k_grasp + lam) * grasp
        self._phi = phi_next
        gate_obs = self._observe(obs)
        self._ep_grasps += int(grasp)
        self._ep_steps += 1
        if terminated or truncated:
            steps = max(1, self._ep_steps)
            self.dual.update(self._ep_grasps / steps, self._ep_low_grasps / steps)
        info = {**info, "gate": {"choice": choice, "lambda": lam, "phi": phi_next}}
        return gate_obs, float(reward), terminated, truncated, info


class GatePolicy:
    """Gate + low-level controller as one evaluation policy (deterministic, no LLM)."""

    def __init__(self, gate, low_level, mode_prior: float | None = None) -> None:
        self.gate, self.low_level, self.mode_prior = gate, low_level, mode_prior

    def __call__(self, obs, info) -> np.ndarray:
        a, mode = low_level_proposal(self.low_level, obs)
        c, _ = self.gate.predict(obs if self.mode_prior is None else with_mode(obs, mode), deterministic=True)
        a[0] = 1.0 if int(c) == 1 else -1.0
        return a
