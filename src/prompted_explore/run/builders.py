"""What a run is built from, each from its config group: the training and evaluation envs (the gate's too),
the guidance mixer and its proposer, the guided SAC, the PPO gate, a given low level, and SB3's logger into the
run's metric log."""

from __future__ import annotations

import dataclasses
import inspect
from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.monitor import Monitor

from prompted_explore.agents.guided_sac import GuidedSAC
from prompted_explore.agents.ppo_gate import GateConfig, GateEnv, ModePriorPolicy
from prompted_explore.core.run_identity import is_guided
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.guidance.factory import build_proposer
from prompted_explore.guidance.mixer import EpsilonGreedyMixer
from prompted_explore.guidance.schedule import EpsilonSchedule
from prompted_explore.run.seeds import RunSeeds
from prompted_explore.shaping import PushFirstConfig, PushFirstShaping
from prompted_explore.tracking.mlflow_store import import_mlflow
from prompted_explore.tracking.sb3_writer import MetricLog, MLflowOutputFormat


def build_env(cfg: DictConfig, training: bool, render_mode: str | None = None):
    """The training env (Eq. (1) shaping when enabled, SB3's Monitor) or the bare evaluation env:
    unshaped task reward, no scene files (evaluation picks its scenes explicitly; ``render_mode`` for the
    final episode's GIF). The one place a run's envs are made from ``cfg.env``."""
    env_cfg = OmegaConf.to_container(cfg.env, resolve=True)
    if not training:
        env_cfg["scene_files"] = []
    env = PushGraspEnv(render_mode=render_mode, config=env_cfg)
    if not training:
        return env
    if cfg.shaping.enabled:
        env = PushFirstShaping(env, shaping_config(cfg))
    return Monitor(env)


def runtime_config(runtime: type, group: DictConfig):
    """The runtime dataclass of a config group, filled with the group's value for each of its fields (the
    group's schema is that class plus its selectors, run.config_schema.group_schema: the class is the spec)."""
    params = OmegaConf.to_container(group, resolve=True, throw_on_missing=True)
    return runtime(**{f.name: params[f.name] for f in dataclasses.fields(runtime)})


def shaping_config(cfg: DictConfig) -> PushFirstConfig:
    """Eq. (1)'s coefficients from the shaping group (every field, no defaults in code)."""
    return runtime_config(PushFirstConfig, cfg.shaping)


def gate_config(cfg: DictConfig) -> GateConfig:
    """The gate's terms from the gate group (its discount is the learner's: build_gate_env)."""
    return runtime_config(GateConfig, cfg.gate)


def build_gate_env(cfg: DictConfig, low_level, gate_cfg: GateConfig, mixer) -> GateEnv:
    """The gate's MDP over the unshaped training env (scene files as in training, no Monitor: PPO wraps it),
    its progress term discounted with the method's ``algo.gamma``, PPO's own."""
    env = PushGraspEnv(config=OmegaConf.to_container(cfg.env, resolve=True))
    return GateEnv(env, low_level, gate_cfg, gamma=cfg.algo.gamma, mixer=mixer)


def build_mixer(cfg: DictConfig, output_dir: Path):
    """The ε-greedy mixer and its proposer, or (None, None) when the run is not guided (run_identity.is_guided:
    ``guidance=off guidance.t_guide=5000`` is not guided, as its method name says)."""
    if not is_guided(cfg.guidance):
        return None, None
    seeds = RunSeeds.of(cfg.seed)
    proposer = build_proposer(OmegaConf.to_container(cfg.proposer, resolve=True), output_dir, seed=seeds.proposer,
                              cache_path=cfg.paths.get("proposal_cache"))
    schedule = runtime_config(EpsilonSchedule, cfg.guidance)
    return EpsilonGreedyMixer(proposer, schedule, seed=seeds.mixer), proposer


# keys of conf/algo/ that are the project's, not an SB3 constructor argument (tests check nothing else is dropped)
PROJECT_ALGO_KEYS = ("name", "net_arch", "torch_threads", "ppo")


def sb3_kwargs(algo_cls, conf, **fixed) -> dict:
    """The constructor arguments of ``algo_cls`` (SAC, PPO) passed through from its YAML block, as
    rl-baselines3-zoo does: every key the constructor takes, as written; ``net_arch`` becomes
    ``policy_kwargs``, a numeric ``target_entropy`` a float. ``fixed``: what the run sets (seed, env, ...)."""
    conf = OmegaConf.to_container(conf, resolve=True) if isinstance(conf, DictConfig) else dict(conf)
    params = inspect.signature(algo_cls.__init__).parameters
    kwargs = {k: v for k, v in conf.items() if k in params and k not in PROJECT_ALGO_KEYS}
    if "target_entropy" in kwargs:
        kwargs["target_entropy"] = _number_or_auto(kwargs["target_entropy"])
    return {**kwargs, "policy_kwargs": {"net_arch": list(conf["net_arch"])}, **fixed}


def build_model(cfg: DictConfig, env, mixer, log: MetricLog | None = None) -> GuidedSAC:
    """SB3's SAC with the mixer in its collection; every hyperparameter from ``algo``, passed through.
    ``log`` (a run recorder's) receives SB3's records; without it they go nowhere (the benchmarks)."""
    set_torch_threads(cfg)
    model = GuidedSAC("MlpPolicy", env, mixer=mixer, **sb3_kwargs(SAC, cfg.algo, seed=RunSeeds.of(cfg.seed).learner,
                                                                  device="cpu", verbose=0))
    if log is not None:
        attach_metric_log(model, log)
    return model


def set_torch_threads(cfg: DictConfig) -> None:
    torch.set_num_threads(cfg.algo.torch_threads)


def _number_or_auto(value: str) -> str | float:
    return value if str(value) == "auto" else float(value)


def load_low_level(ref: str | Path, tracking_uri: str | None) -> SAC:
    """A SAC low-level controller from a path or an MLflow artifact URI (runs:/<id>/model.zip) of the
    store at ``tracking_uri``."""
    ref = str(ref)
    if ref.startswith("runs:/"):
        ref = import_mlflow().artifacts.download_artifacts(ref, tracking_uri=tracking_uri)
    if not Path(ref).exists():
        raise FileNotFoundError(f"gate.low_level: no model at {ref}")
    return SAC.load(ref, device="cpu")


def attach_metric_log(model, log: MetricLog, step_offset: int = 0) -> None:
    """SB3's logger (losses/*, train/*) goes to the run's metric log; a loaded model needs it set again. SB3
    logs at the model's own timestep: ``step_offset`` makes the gate's PPO log at the method's env steps."""
    model.set_logger(Logger(folder=None, output_formats=[MLflowOutputFormat(log, step_offset)]))


def build_gate(cfg: DictConfig, env: GateEnv) -> PPO:
    """The PPO gate over ``env`` (``algo.ppo`` passed through; the mode-prior policy when ``gate.mode_prior`` is set)."""
    prior = env.cfg.mode_prior
    policy, extra = ("MlpPolicy", {}) if prior is None else (ModePriorPolicy, {"mode_prior": prior})
    kwargs = sb3_kwargs(PPO, cfg.algo.ppo, seed=RunSeeds.of(cfg.seed).learner, device="cpu", verbose=0,
                        gamma=env.gamma)  # PPO discounts as the progress term does (potential-based shaping)
    kwargs["policy_kwargs"].update(extra)
    return PPO(policy, Monitor(env), **kwargs)
