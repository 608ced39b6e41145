"""Structured config schemas registered in Hydra's ConfigStore: a typo fails at compose time.

``env`` and ``proposer`` stay open mappings here; their own builders reject unknown keys.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING


@dataclass
class ShapingConf:
    """Types only: the values live in conf/shaping/push_first.yaml (defaults of shaping.PushFirstConfig
    are for library use); absent with shaping=none."""

    name: str = MISSING  # none | push_first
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


@dataclass
class GuidanceConf:
    name: str = MISSING
    t_guide: int = 0  # env steps; 0 disables guidance
    eps0: float = 1.0
    schedule: str = "linear"  # linear | exponential | step | constant


@dataclass
class PPOConf:
    n_steps: int = 256
    batch_size: int = 64
    n_epochs: int = 10
    learning_rate: float = 3e-4
    ent_coef: float = 0.01
    net_arch: list = field(default_factory=lambda: [64, 64])


@dataclass
class AlgoConf:
    name: str = MISSING
    learning_rate: float = 3e-4
    buffer_size: int = 100_000
    batch_size: int = 256
    learning_starts: int = 500
    gamma: float = 0.95
    tau: float = 0.005
    train_freq: int = 1
    gradient_steps: int = 1
    net_arch: list = field(default_factory=lambda: [256, 256])
    ent_coef: str = "auto"  # "auto", "auto_<init>" or a fixed temperature such as "0.01"
    target_entropy: str = "auto"  # with an automatic ent_coef: "auto" (-dim A) or a number
    torch_threads: int = 1
    ppo: Optional[PPOConf] = None  # algo=ppo_gate only: the gate's PPO hyperparameters


@dataclass
class BudgetConf:
    name: str = MISSING
    total_steps: int = MISSING
    t_guide: int = 5000  # the guidance window that guidance=window uses at this budget
    eval_every: int = MISSING
    eval_episodes: int = MISSING
    final_eval_episodes: int = MISSING
    eval_scene_files: bool = True
    checkpoint_every: int = 0  # env steps; 0 disables checkpoints (metrics are then committed at once)
    thresholds: list = field(default_factory=lambda: [0.5, 0.7, 0.9])


@dataclass
class LoggerConf:
    tracking_uri: str = MISSING
    experiment: str = "prompted-explore"
    log_every: int = 100
    progress_bar: bool = True
    gif: bool = True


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
    enabled: bool = False
    k_prog: float = 0.5
    k_grasp: float = 0.02
    target_grasp_rate: float = 0.5
    dual_lr: float = 0.05
    lambda_init: float = 0.0
    clearance: float = 0.04
    low_level: Optional[str] = None  # path to a SAC .zip or runs:/<run_id>/model.zip; None: train it first
    low_level_fraction: float = 0.7  # share of the budget for the low-level SAC when it is trained here


@dataclass
class TrainConf:
    env: dict = field(default_factory=dict)
    shaping: ShapingConf = field(default_factory=ShapingConf)
    guidance: GuidanceConf = field(default_factory=GuidanceConf)
    proposer: dict = field(default_factory=dict)
    gate: GateConf = field(default_factory=GateConf)
    algo: AlgoConf = field(default_factory=AlgoConf)
    budget: BudgetConf = field(default_factory=BudgetConf)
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
    from prompted_explore.run_identity import register_method_resolver

    register_method_resolver()
    cs = ConfigStore.instance()
    cs.store(name="train_schema", node=TrainConf)
