"""Domains of the numeric settings: a value outside its domain fails before any work, naming the key.

The schema (``run.config_schema``) checks types at compose time; a type cannot say that a guidance window is not
negative (``guidance.t_guide=-5`` used to train silently as an unguided run) or that a discount lies in [0, 1].
Each rule is a key, a predicate and the domain as a reader would write it. A key a composition lacks (the
shaping terms with ``shaping=none``, the PPO block without the gate) is skipped; ``None`` is allowed where the
schema makes the key optional.
"""

from __future__ import annotations

from collections.abc import Callable

from omegaconf import DictConfig, OmegaConf


def _in(lo: float, hi: float, lo_open: bool = False, hi_open: bool = False) -> Callable[[float], bool]:
    return lambda v: (lo < v if lo_open else lo <= v) and (v < hi if hi_open else v <= hi)


NON_NEGATIVE, POSITIVE, UNIT = (lambda v: v >= 0), (lambda v: v > 0), _in(0.0, 1.0)
OPEN_UNIT_RIGHT = _in(0.0, 1.0, lo_open=True)
DOMAINS: dict[str, tuple[Callable[[float], bool], str]] = {
    "seed": (NON_NEGATIVE, ">= 0"),
    "env.task.max_primitives": (POSITIVE, ">= 1 primitive per episode"),
    "guidance.t_guide": (NON_NEGATIVE, ">= 0 env steps (0: no guidance)"),
    "guidance.eps0": (UNIT, "in [0, 1]"),
    "guidance.decay_to": (_in(0.0, 1.0, lo_open=True, hi_open=True), "in (0, 1)"),
    "guidance.steps": (POSITIVE, ">= 1 stage"),
    "budget.total_steps": (POSITIVE, "> 0 env steps"),
    "budget.t_guide": (NON_NEGATIVE, ">= 0 env steps"),
    "budget.eval_every": (NON_NEGATIVE, ">= 0 env steps (0: no periodic evaluation)"),
    "budget.eval_early_every": (NON_NEGATIVE, ">= 0 env steps"),
    "budget.eval_early_until": (NON_NEGATIVE, ">= 0 env steps"),
    "budget.eval_episodes": (POSITIVE, ">= 1 episode"),
    "budget.final_eval_episodes": (POSITIVE, ">= 1 episode"),
    "budget.checkpoint_every": (NON_NEGATIVE, ">= 0 env steps (0: no checkpoints)"),
    "algo.learning_rate": (POSITIVE, "> 0"),
    "algo.buffer_size": (POSITIVE, ">= 1 transition"),
    "algo.batch_size": (POSITIVE, ">= 1"),
    "algo.learning_starts": (NON_NEGATIVE, ">= 0 env steps"),
    "algo.gamma": (UNIT, "in [0, 1]"),
    "algo.tau": (OPEN_UNIT_RIGHT, "in (0, 1]"),
    "algo.train_freq": (POSITIVE, ">= 1 env step"),
    "algo.gradient_steps": (lambda v: v >= 1 or v == -1, ">= 1, or -1 (as many as env steps)"),
    "algo.torch_threads": (POSITIVE, ">= 1"),
    "algo.ppo.n_steps": (POSITIVE, ">= 1"),
    "algo.ppo.batch_size": (POSITIVE, ">= 1"),
    "algo.ppo.n_epochs": (POSITIVE, ">= 1"),
    "algo.ppo.learning_rate": (POSITIVE, "> 0"),
    "algo.ppo.ent_coef": (NON_NEGATIVE, ">= 0"),
    "shaping.lambda_0": (NON_NEGATIVE, ">= 0"),
    "shaping.tau_cut": (POSITIVE, "> 0 primitives"),
    "shaping.n_push": (NON_NEGATIVE, ">= 0 pushes"),
    "shaping.kappa_0": (NON_NEGATIVE, ">= 0"),
    "shaping.kappa_tax": (NON_NEGATIVE, ">= 0"),
    "shaping.b_grasp": (NON_NEGATIVE, ">= 0 grasp attempts"),
    "shaping.lambda_time": (NON_NEGATIVE, ">= 0"),
    "shaping.t_max": (POSITIVE, ">= 1 primitive"),
    "shaping.w_ws": (NON_NEGATIVE, ">= 0"),
    "gate.k_prog": (NON_NEGATIVE, ">= 0"),
    "gate.k_grasp": (NON_NEGATIVE, ">= 0"),
    "gate.target_grasp_rate": (UNIT, "in [0, 1], or null (the low level's own rate)"),
    "gate.dual_lr": (NON_NEGATIVE, ">= 0"),
    "gate.lambda_init": (NON_NEGATIVE, ">= 0"),
    "gate.clearance": (POSITIVE, "> 0 m"),
    "gate.mode_prior": (_in(0.5, 1.0, hi_open=True), "in [0.5, 1), or null (a uniform start)"),  # as ppo_gate.GateConfig
    "gate.low_level_fraction": (_in(0.0, 1.0, lo_open=True, hi_open=True), "in (0, 1)"),
}


def check_domains(cfg: DictConfig) -> None:
    """Raise ValueError naming every key whose value lies outside its domain (all of them, not the first)."""
    bad = []
    for key, (ok, domain) in DOMAINS.items():
        value = OmegaConf.select(cfg, key, default=None)
        if value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
            continue
        if value != value or not ok(value):  # NaN is outside every domain
            bad.append(f"{key}={value!r} (must be {domain})")
    thresholds = OmegaConf.select(cfg, "budget.thresholds", default=None) or []
    bad += [f"budget.thresholds contains {t!r} (each must be in (0, 1])" for t in thresholds
            if not isinstance(t, (int, float)) or not OPEN_UNIT_RIGHT(t)]
    if bad:
        raise ValueError("config values outside their domain: " + "; ".join(bad))
