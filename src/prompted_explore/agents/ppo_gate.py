"""PPO high-level gate (Sec. III-G): a Discrete(2) policy picks push (0) or grasp (1); a pretrained
SAC low-level controller fills in the chosen primitive's parameters.

Gate reward:  r~_t = r_task + k_prog * (gamma * Phi(s') - Phi(s)) - k_grasp * 1{grasp} - lambda_t * 1{grasp}

Phi(s) is the progress potential: the room of the target's best closing axis (min over the axis'
two sides of the free gap) divided by the room a finger needs, capped at 1 — 1 once some direct
grasp can close, 0 while the target is boxed in; 0 when the target is gone. The shaping term is
potential-based with the learner's own gamma, so it leaves the optimal gate unchanged.
lambda_t is a Lagrange multiplier on the grasp rate, updated by dual ascent after every episode:
lambda <- max(0, lambda + dual_lr * (episode grasp rate - target_grasp_rate)).

During the guidance window the low-level parameters can still come from a validated proposal of
the chosen primitive (epsilon-greedy, as for SAC).
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from prompted_explore.envs.primitive_schema import GRASP_SLICE, PUSH_SLICE


@dataclass(frozen=True)
class GateConfig:
    k_prog: float = 0.5
    k_grasp: float = 0.02
    gamma: float = 0.95  # must equal the learner's gamma (potential-based shaping)
    target_grasp_rate: float = 0.5
    dual_lr: float = 0.05
    lambda_init: float = 0.0
    clearance: float = 0.04  # room a finger needs beside the target (m), normalises Phi


def progress_potential(abstraction: dict, clearance: float) -> float:
    t = abstraction.get("target")
    if t is None:
        return 0.0
    g = [s["gap"] for s in t["sides"]]
    room = max(min(g[0], g[2]), min(g[1], g[3]))
    return float(min(1.0, room / clearance))


class DualGraspRate:
    """lambda_t by projected dual ascent on (grasp rate - target)."""

    def __init__(self, target: float, lr: float, init: float = 0.0) -> None:
        if not 0.0 <= target <= 1.0:
            raise ValueError("target grasp rate must lie in [0, 1]")
        self.target, self.lr, self.value = target, lr, init

    def update(self, grasp_rate: float) -> float:
        self.value = max(0.0, self.value + self.lr * (grasp_rate - self.target))
        return self.value


class GateEnv(gym.Wrapper):
    """Turns PushGrasp-v0 into the gate's MDP: actions {0: push, 1: grasp}, the gate reward above."""

    def __init__(self, env: gym.Env, low_level, config: GateConfig | None = None, mixer=None) -> None:
        super().__init__(env)
        self.low_level = low_level
        self.cfg = config or GateConfig()
        self.mixer = mixer
        self.dual = DualGraspRate(self.cfg.target_grasp_rate, self.cfg.dual_lr, self.cfg.lambda_init)
        self.action_space = gym.spaces.Discrete(2)
        self.t = 0  # env steps, for the guidance schedule
        self._obs = None
        self._phi = 0.0
        self._ep_grasps = 0
        self._ep_steps = 0
        self.sources = {"llm": 0, "policy": 0}

    def state(self) -> dict:
        """What a checkpoint keeps: the dual variable, the guidance clock and the source counters."""
        return {"lambda": self.dual.value, "t": self.t, "sources": dict(self.sources)}

    def load_state(self, state: dict) -> None:
        self.dual.value, self.t = float(state["lambda"]), int(state["t"])
        self.sources.update(state["sources"])

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._obs = obs
        self._phi = progress_potential(info["abstraction"], self.cfg.clearance)
        self._ep_grasps = self._ep_steps = 0
        return obs, info

    def low_level_action(self, choice: int) -> np.ndarray:
        a, _ = self.low_level.predict(self._obs, deterministic=True)
        a = np.array(a, dtype=np.float32).reshape(-1)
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
        obs, _, terminated, truncated, info = self.env.step(self.low_level_action(choice))
        self.t += 1
        r_task = self.env.unwrapped.cfg.task.success_reward if info["success"] else 0.0
        phi_next = 0.0 if terminated else progress_potential(info["abstraction"], self.cfg.clearance)
        grasp = 1.0 if choice == 1 else 0.0
        lam = self.dual.value
        reward = r_task + self.cfg.k_prog * (self.cfg.gamma * phi_next - self._phi) - (self.cfg.k_grasp + lam) * grasp
        self._phi, self._obs = phi_next, obs
        self._ep_grasps += int(grasp)
        self._ep_steps += 1
        if terminated or truncated:
            self.dual.update(self._ep_grasps / max(1, self._ep_steps))
        info = {**info, "gate": {"choice": choice, "lambda": lam, "phi": phi_next}}
        return obs, float(reward), terminated, truncated, info


class GatePolicy:
    """Gate + low-level controller as one evaluation policy (deterministic, no LLM)."""

    def __init__(self, gate, low_level) -> None:
        self.gate, self.low_level = gate, low_level

    def __call__(self, obs, info) -> np.ndarray:
        c, _ = self.gate.predict(obs, deterministic=True)
        a, _ = self.low_level.predict(obs, deterministic=True)
        a = np.array(a, dtype=np.float32).reshape(-1)
        a[0] = 1.0 if int(c) == 1 else -1.0
        return a
