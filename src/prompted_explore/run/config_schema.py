"""Structured config schemas registered in Hydra's ConfigStore: a typo fails at compose time.

Types only: every value lives once, in the group's YAML under conf/ (a field here is MISSING unless
its absence means something, like ``algo.ppo`` or the optional paths). A group with a runtime config
dataclass (guidance: ``EpsilonSchedule``, shaping: ``PushFirstConfig``, gate: ``GateConfig``) takes its schema from it (``group_schema``),
so the runtime class is the one spec and the builders fill it from the group (``run.builders``). ``env`` and
``proposer`` stay open mappings; their own builders check them (``PushGraspEnv``'s config,
``guidance.proposer_conf``). In ``run/`` because the runtime classes live in the layers below it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, make_dataclass
from typing import Any, Optional, get_type_hints

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, OmegaConf

from prompted_explore.agents.ppo_gate import GateConfig
from prompted_explore.guidance.schedule import EpsilonSchedule
from prompted_explore.shaping import PushFirstConfig


def group_schema(schema_name: str, runtime: type, /, **own: tuple[type, Any]) -> type:
    """The Hydra schema of a config group whose runtime config is the dataclass ``runtime``: its fields
    (every one MISSING here, as it has no default there) plus the group's ``own`` fields (name: (type,
    default)), which select the group's behaviour rather than configure it. One spec: a field added to the
    runtime class is a key of the group, typed, with no second list to keep in step."""
    hints = get_type_hints(runtime)
    selectors = [(key, typ, default) for key, (typ, default) in own.items()]
    schema = make_dataclass(schema_name, selectors + [(f.name, hints[f.name], MISSING) for f in fields(runtime)])
    schema.__module__ = __name__  # it is this module's (make_dataclass would name ``types``)
    return schema


# name: none | push_first | push_first_v0 | push_goal; the terms are absent with shaping=none
ShapingConf = group_schema("ShapingConf", PushFirstConfig, name=(str, MISSING), enabled=(bool, False))


# name: window | off; t_guide: env steps, 0 disables guidance
GuidanceConf = group_schema("GuidanceConf", EpsilonSchedule, name=(str, MISSING))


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


# name: none | ppo | ppo_uniform; the low level: a path to a SAC .zip or runs:/<run_id>/model.zip, None: trained first on low_level_fraction
# of the budget (run.phases)
GateConf = group_schema("GateConf", GateConfig, name=(str, MISSING), enabled=(bool, MISSING),
                        low_level=(Optional[str], MISSING), low_level_fraction=(float, MISSING))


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
    if not OmegaConf.has_resolver("cpu_pin_env"):  # conf/hydra/launcher/ray.yaml: the pin for the cluster's workers
        from prompted_explore.core.cpu_pin import worker_env

        OmegaConf.register_new_resolver("cpu_pin_env", worker_env)
    cs = ConfigStore.instance()
    cs.store(name="train_schema", node=TrainConf)
