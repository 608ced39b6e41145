"""Push-first reward shaping, Eq. (1) of the paper, as a gymnasium wrapper (training only).

    r_t = r_task,t
          + w_push(tau) * 1{c_t = push} * 1{cnt_push < N_push}
          - (kappa_0 + kappa_tax * 1{cnt_grasp >= B_grasp}) * 1{c_t = grasp}
          + w_time * (-lambda_time * (1 + eta * tau / T_max))
          + w_ws * phi_ws(s_{t+1})
    w_push(tau) = lambda_0 * max(0, 1 - tau / tau_cut)

tau is the within-episode step index of the action (0 for the first), cnt_push the early-push bonuses
already paid this episode, cnt_grasp the grasp attempts before this one, phi_ws(s') = -(number of
blocks that left the workspace with this step) <= 0. Counters reset with the episode.

``push_bonus`` says which pushes earn w_push: ``early`` (Eq. (1) as printed: every push while the
bonus lasts) or ``unblocking`` (an extension, reported beside Eq. (1), never in its place: only a push
that turns a target with no free closing axis into one with at least one, i.e. a push that makes a
grasp possible). The second is the goal-oriented push reward of Xu et al. (2021), who pay a push only
when it raises the target's grasp affordance; here the affordance is the scene abstraction's free
closing axes, the same geometry that decides whether a grasp can close. It cannot be farmed: pushes in
a scene whose target is already graspable earn nothing.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import gymnasium as gym

PUSH_BONUS = ("early", "unblocking")


@dataclass(frozen=True)
class PushFirstConfig:
    """Eq. (1)'s coefficients. No defaults: the values live once, in conf/shaping/push_first.yaml
    (run.builders.shaping_config); a library user spells them out."""

    lambda_0: float
    tau_cut: float
    n_push: int
    kappa_0: float
    kappa_tax: float
    b_grasp: int
    w_time: float
    lambda_time: float
    eta: float
    t_max: int
    w_ws: float
    push_bonus: str  # early (Eq. (1)) | unblocking (only pushes that free a closing axis)

    def __post_init__(self) -> None:
        if self.push_bonus not in PUSH_BONUS:
            raise ValueError(f"shaping.push_bonus must be one of {PUSH_BONUS}, got {self.push_bonus!r}")
        if self.tau_cut <= 0 or self.t_max <= 0:
            raise ValueError("tau_cut and t_max must be > 0")
        if self.n_push < 0 or self.b_grasp < 0:
            raise ValueError("n_push and b_grasp must be >= 0")


def shaped_reward(cfg: PushFirstConfig, r_task: float, is_push: bool, tau: int, cnt_push: int, cnt_grasp: int,
                  blocks_left_workspace: int, unblocked: bool = False) -> tuple[float, dict]:
    """Eq. (1): the shaped reward and its terms (``unblocked``: this push freed a closing axis, which
    ``push_bonus=unblocking`` requires for the bonus)."""
    w_push = cfg.lambda_0 * max(0.0, 1.0 - tau / cfg.tau_cut)
    earns = cfg.push_bonus == "early" or unblocked
    push_bonus = w_push if (is_push and earns and cnt_push < cfg.n_push) else 0.0
    grasp_cost = 0.0 if is_push else cfg.kappa_0 + (cfg.kappa_tax if cnt_grasp >= cfg.b_grasp else 0.0)
    time_term = cfg.w_time * (-cfg.lambda_time * (1.0 + cfg.eta * tau / cfg.t_max))
    ws_term = cfg.w_ws * (-float(blocks_left_workspace))
    total = r_task + push_bonus - grasp_cost + time_term + ws_term
    return total, {"r_task": r_task, "push_bonus": push_bonus, "grasp_cost": grasp_cost, "time": time_term, "workspace": ws_term}


class PushFirstShaping(gym.Wrapper):
    """Replaces the env's reward with Eq. (1); ``info['shaping']`` holds the terms and the task reward."""

    def __init__(self, env: gym.Env, config: PushFirstConfig) -> None:
        super().__init__(env)
        self.cfg = config
        self._tau = 0
        self._cnt_push = 0
        self._cnt_grasp = 0
        self._graspable = True

    def reset(self, **kwargs):
        self._tau = self._cnt_push = self._cnt_grasp = 0
        obs, info = self.env.reset(**kwargs)
        self._graspable = _graspable(info)
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        is_push = info["primitive"] == "push"
        r_task = self.env.unwrapped.cfg.task.success_reward if info["success"] else 0.0
        graspable, was = _graspable(info), self._graspable
        self._graspable = graspable
        total, terms = shaped_reward(self.cfg, r_task, is_push, self._tau, self._cnt_push, self._cnt_grasp,
                                     len(info["left_workspace"]), unblocked=is_push and graspable and not was)
        if terms["push_bonus"] > 0:
            self._cnt_push += 1
        if not is_push:
            self._cnt_grasp += 1
        self._tau += 1
        info = {**info, "shaping": {**terms, "env_reward": reward, "config": asdict(self.cfg)}}
        return obs, float(total), terminated, truncated, info


def _graspable(info: dict) -> bool:
    """Whether the target has a free closing axis (False once it is off the table)."""
    target = info["abstraction"].get("target")
    return bool(target and target["free_grasp_yaws"])
