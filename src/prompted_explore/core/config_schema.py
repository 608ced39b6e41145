"""Structured config schemas registered in Hydra's ConfigStore: a typo fails at compose time.

Types only: every value lives once, in the group's YAML under conf/ (a field here is MISSING unless
its absence means something, like ``algo.ppo`` or the optional paths). ``env`` and ``proposer`` stay
open mappings; their own builders check them (``PushGraspEnv``'s config, ``guidance.proposer_conf``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING


@dataclass
class ShapingConf:
    """Types only: the values live in conf/shaping/push_first.yaml (shaping.PushFirstConfig, built from
    them by run.builders.shaping_config, has no defaults either); absent with shaping=none."""

    name: str = MISSING  # none | push_first | push_first_v0 | push_goal
    enabled: bool = False
    lambda_0: float = MISSING
    tau_cut: float = MISSING
    n_push: int = MISSING
    kappa_0: float = MISSING
    kappa_tax: float = MISSING
    b_grasp: int = MISSING
    w_time: float = MISSING
    lambda_time: float = MISSING
    eta: float = MISSING
    t_max: int = MISSING
    w_ws: float = MISSING
    push_bonus: str = MISSING  # early (Eq. (1)) | unblocking (shaping/push_first.py)


@dataclass
class GuidanceConf:
    name: str = MISSING
    t_guide: int = MISSING  # env steps; 0 disables guidance
    eps0: float = MISSING
    schedule: str = MISSING  # linear | exponential | step | constant


@dataclass
class PPOConf:
    n_steps: int = MISSING
    batch_size: int = MISSING
    n_epochs: int = MISSING
    learning_rate: float = MISSING
    ent_coef: float = MISSING
    net_arch: list = MISSING


@dataclass
class AlgoConf:
    name: str = MISSING
    learning_rate: float = MISSING
    buffer_size: int = MISSING
    batch_size: int = MISSING
    learning_starts: int = MISSING
    gamma: float = MISSING
    tau: float = MISSING
    train_freq: int = MISSING
    gradient_steps: int = MISSING
    net_arch: list = MISSING
    ent_coef: str = MISSING  # "auto", "auto_<init>" or a fixed temperature such as "0.01"
    target_entropy: str = MISSING  # with an automatic ent_coef: "auto" (-dim A) or a number
    torch_threads: int = MISSING
    ppo: Optional[PPOConf] = None  # algo=ppo_gate only: the gate's PPO hyperparameters


@dataclass
class BudgetConf:
    name: str = MISSING
    total_steps: int = MISSING
    t_guide: int = MISSING  # the guidance window that guidance=window uses at this budget
    eval_every: int = MISSING
    eval_early_every: int = MISSING  # denser evaluations up to eval_early_until (0: none), for time-to-success
    eval_early_until: int = MISSING
    eval_episodes: int = MISSING
    final_eval_episodes: int = MISSING
    eval_scene_files: bool = MISSING
    checkpoint_every: int = MISSING  # env steps; 0 disables checkpoints (metrics are then committed at once)
    thresholds: list = MISSING


@dataclass
class EvalSetConf:
    name: str = MISSING  # tuned | heldout
    seed_offset: int = MISSING  # first seed of the seeded evaluation episodes (evaluation.evaluator)
    scenes: str = MISSING  # folder of scene files, relative to paths.root


@dataclass
class LoggerConf:
    tracking_uri: str = MISSING
    experiment: str = MISSING
    log_every: int = MISSING
    progress_bar: bool = MISSING
    gif: bool = MISSING


@dataclass
class PathsConf:
    root: str = MISSING
    output_dir: str = MISSING
    proposal_cache: Optional[str] = None  # shared SQLite proposal cache; None: one per run
    low_level_snapshots: Optional[str] = None  # SAC-phase snapshots shared with the PPO gate; None: off
    eval_scenes: Optional[str] = None  # scene files of the final evaluation (budget.eval_scene_files)


@dataclass
class GateConf:
    name: str = MISSING  # none | ppo
    enabled: bool = MISSING
    k_prog: float = MISSING
    k_grasp: float = MISSING
    target_grasp_rate: Optional[float] = MISSING  # None: the low level's own rate in the same states
    dual_lr: float = MISSING
    lambda_init: float = MISSING
    clearance: float = MISSING
    mode_prior: Optional[float] = MISSING  # P(untrained gate picks the low level's mode); None: uniform start
    low_level: Optional[str] = MISSING  # path to a SAC .zip or runs:/<run_id>/model.zip; None: train it first
    low_level_fraction: float = MISSING  # share of the budget for the low-level SAC when it is trained here


@dataclass
class TrainConf:
    env: dict = field(default_factory=dict)
    shaping: ShapingConf = field(default_factory=ShapingConf)
    guidance: GuidanceConf = field(default_factory=GuidanceConf)
    proposer: dict = field(default_factory=dict)
    gate: GateConf = field(default_factory=GateConf)
    algo: AlgoConf = field(default_factory=AlgoConf)
    budget: BudgetConf = field(default_factory=BudgetConf)
    eval_set: EvalSetConf = field(default_factory=EvalSetConf)
    logger: LoggerConf = field(default_factory=LoggerConf)
    paths: PathsConf = field(default_factory=PathsConf)
    experiment: Optional[Any] = None
    calib: Optional[Any] = None
    sweep: Optional[Any] = None
    method: str = MISSING
    seed: int = 0
    # true: continue the run in paths.output_dir from its checkpoint (same MLflow run); auto: continue
    # when a checkpoint of this config is there, else start (run_identity.resume_wanted)
    resume: Any = False
    run_name: str = MISSING
    variant: Optional[str] = None  # the calibration variant (conf/calib/), None for every other run


def register() -> None:
    from prompted_explore.core.run_identity import register_method_resolver

    register_method_resolver()
    cs = ConfigStore.instance()
    cs.store(name="train_schema", node=TrainConf)
