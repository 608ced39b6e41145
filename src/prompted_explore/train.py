"""The training app: ``python -m prompted_explore.train [group=option ...] [experiment=NAME]``.

Composes env / shaping / guidance / proposer / algo / budget / logger / paths (``conf/train.yaml``),
trains SAC (with LLM-guided collection when the guidance window is open), evaluates on the unshaped
task reward with the LLM off, and records everything in MLflow.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import hydra
import numpy as np
from omegaconf import DictConfig, OmegaConf

from prompted_explore.config_schema import register
from prompted_explore.run_identity import (
    VOLATILE,
    check_method,
    check_resume,
    config_hash,
    resume_wanted,
    write_identity,
)

register()


def build_env(cfg: DictConfig, training: bool):
    from stable_baselines3.common.monitor import Monitor

    from prompted_explore.envs.env import PushGraspEnv
    from prompted_explore.shaping import PushFirstConfig, PushFirstShaping

    env_cfg = OmegaConf.to_container(cfg.env, resolve=True)
    if not training:
        env_cfg["scene_files"] = []  # evaluation picks its scenes explicitly
    env = PushGraspEnv(config=env_cfg)
    if not training:
        return env
    if cfg.shaping.enabled:
        params = {k: v for k, v in OmegaConf.to_container(cfg.shaping, resolve=True, throw_on_missing=True).items()
                  if k not in ("name", "enabled")}
        env = PushFirstShaping(env, PushFirstConfig(**params))
    return Monitor(env)


def build_mixer(cfg: DictConfig, output_dir: Path):
    if cfg.guidance.t_guide <= 0:
        return None, None
    from prompted_explore.guidance.factory import build_proposer
    from prompted_explore.guidance.mixer import EpsilonGreedyMixer
    from prompted_explore.guidance.schedule import EpsilonSchedule

    proposer = build_proposer(OmegaConf.to_container(cfg.proposer, resolve=True), output_dir, seed=cfg.seed,
                              cache_path=cfg.paths.get("proposal_cache"))
    schedule = EpsilonSchedule(cfg.guidance.t_guide, cfg.guidance.eps0, cfg.guidance.schedule)
    return EpsilonGreedyMixer(proposer, schedule, seed=cfg.seed + 17), proposer


def build_model(cfg: DictConfig, env, mixer):
    import torch

    from prompted_explore.agents.guided_sac import GuidedSAC

    torch.set_num_threads(cfg.algo.torch_threads)
    a = cfg.algo
    model = GuidedSAC(
        "MlpPolicy", env, mixer=mixer, seed=cfg.seed, device="cpu", verbose=0,
        learning_rate=a.learning_rate, buffer_size=a.buffer_size, batch_size=a.batch_size,
        learning_starts=a.learning_starts, gamma=a.gamma, tau=a.tau, train_freq=a.train_freq,
        gradient_steps=a.gradient_steps, ent_coef=a.ent_coef, target_entropy=_number_or_auto(a.target_entropy),
        policy_kwargs={"net_arch": list(a.net_arch)},
    )
    attach_mlflow_logger(model)
    return model


def _number_or_auto(value: str) -> str | float:
    return value if str(value) == "auto" else float(value)


def git_commit(root: str) -> str:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def load_low_level(ref: str):
    """A SAC low-level controller from a path or an MLflow artifact URI (runs:/<id>/model.zip)."""
    from stable_baselines3 import SAC

    if ref.startswith("runs:/"):
        from prompted_explore.tracking.mlflow_store import import_mlflow

        ref = import_mlflow().artifacts.download_artifacts(ref)
    if not Path(ref).exists():
        raise FileNotFoundError(f"gate.low_level: no model at {ref}")
    return SAC.load(ref, device="cpu")


def attach_mlflow_logger(model, step_offset: int = 0) -> None:
    """SB3's logger (losses/*, train/*) goes to MLflow; a loaded model needs it set again. SB3 logs at
    the model's own timestep: ``step_offset`` makes the gate's PPO log at the method's env steps."""
    from stable_baselines3.common.logger import Logger

    from prompted_explore.tracking.sb3_writer import MLflowOutputFormat

    model.set_logger(Logger(folder=None, output_formats=[MLflowOutputFormat(step_offset)]))


def check_consistency(cfg: DictConfig) -> None:
    """Cross-group rules a schema cannot express; fail before any work is done."""
    check_method(cfg)
    if cfg.budget.eval_scene_files and not (cfg.paths.eval_scenes and Path(cfg.paths.eval_scenes).is_dir()):
        raise ValueError(f"budget.eval_scene_files needs the scene folder paths.eval_scenes ({cfg.paths.eval_scenes!r} "
                         "is not a directory; experiments/make_scenes.py writes one)")
    if cfg.gate.enabled and cfg.algo.get("ppo") is None:
        raise ValueError("gate=ppo needs algo=ppo_gate (the gate's PPO hyperparameters); experiment=llm_sac_ppo_gate sets both")
    if not cfg.gate.enabled and cfg.algo.get("ppo") is not None:
        raise ValueError("algo=ppo_gate trains a PPO gate: use it with gate=ppo")


def write_gate_boundary(cfg: DictConfig, ckpt_dir: Path, run_id: str, low_steps: int, reached: dict, mixer,
                        sources: dict, history: list, metrics: list) -> None:
    """The checkpoint at the end of the gate method's SAC phase: a kill from here on resumes in the gate."""
    from prompted_explore.agents.checkpoint import write_checkpoint

    write_checkpoint(ckpt_dir, None, run_id, low_steps, 0,
                     {"reached": {str(k): v for k, v in reached.items()}, "history": [], "recent": []}, mixer,
                     {"phase": "gate", "gate_env": {"lambda": cfg.gate.lambda_init, "t": low_steps, "sources": {}},
                      "low_steps": low_steps, "sac_sources": sources, "sac_history": history}, metrics)


class _FrozenMixer:
    """A mixer state read from a snapshot, in the shape write_checkpoint asks for."""

    def __init__(self, state: dict) -> None:
        self._state = state

    def state(self) -> dict:
        return self._state


def fork_low_level(cfg: DictConfig, snap_dir: Path, ckpt_dir: Path, out: Path, run_id: str, low_steps: int) -> str | None:
    """Start a gate run from a finished donor's SAC-phase snapshot (agents.low_level_snapshot): its
    low level, proposal records and the phase-boundary checkpoint carrying the donor's metrics up to
    the boundary (written to this run on resume). Returns the donor's run id, or None to train here."""
    import shutil

    from prompted_explore.agents.low_level_snapshot import donor_metrics, find_snapshot
    from prompted_explore.tracking.mlflow_store import import_mlflow

    client = import_mlflow().tracking.MlflowClient()
    snap = find_snapshot(snap_dir, client)
    if snap is None:
        return None
    shutil.copyfile(snap_dir / "low_level.zip", out / "low_level.zip")
    if (snap_dir / "proposals.jsonl").exists():
        shutil.copyfile(snap_dir / "proposals.jsonl", out / "proposals.jsonl")
    mixer = _FrozenMixer(snap["mixer"]) if snap["mixer"] is not None else None
    write_gate_boundary(cfg, ckpt_dir, run_id, low_steps, snap["reached"], mixer, snap["sources"], snap["history"],
                        donor_metrics(client, snap["donor_run_id"], low_steps))
    return snap["donor_run_id"]


def train_gate(cfg: DictConfig, low_level, mixer, eval_env, steps: int, offset: int, reached: dict, run_id: str,
               ckpt_dir: Path, state: dict | None, carry: dict):
    """Phase 2 of the gate method: PPO over the low level for ``steps`` env steps after ``offset``.

    Checkpointed like the SAC phase (PPO model, dual variable, counters, RNG); ``state`` is a gate-phase
    checkpoint to continue from, ``carry`` what the SAC phase leaves for the end of the run.
    """
    from stable_baselines3 import PPO
    from stable_baselines3.common.monitor import Monitor

    from prompted_explore.agents.callbacks import TrainingCallback
    from prompted_explore.agents.checkpoint import CheckpointCallback, restore, restore_run_state
    from prompted_explore.agents.ppo_gate import GateConfig, GateEnv, GatePolicy
    from prompted_explore.envs.env import PushGraspEnv

    g, p = cfg.gate, cfg.algo.ppo
    gate_cfg = GateConfig(k_prog=g.k_prog, k_grasp=g.k_grasp, gamma=cfg.algo.gamma, target_grasp_rate=g.target_grasp_rate,
                          dual_lr=g.dual_lr, lambda_init=g.lambda_init, clearance=g.clearance)
    base = PushGraspEnv(config=OmegaConf.to_container(cfg.env, resolve=True))
    env = GateEnv(base, low_level, gate_cfg, mixer)
    env.t = offset  # the guidance window counts env steps of the whole method
    gate = None
    cb = TrainingCallback(eval_env, cfg.budget.eval_every, cfg.budget.eval_episodes, cfg.budget.thresholds, cfg.seed,
                          offset + steps, cfg.logger.log_every, cfg.logger.progress_bar,
                          make_policy=lambda: GatePolicy(gate, low_level), step_offset=offset, reached=reached)
    done = 0
    if state is not None and state.get("phase") == "gate":
        if state["phase_timesteps"] > 0:
            gate, state = restore(ckpt_dir, PPO, Monitor(env), mixer, cb)
            done = int(state["phase_timesteps"])
        else:  # killed between the phases: only the run state to restore
            restore_run_state(ckpt_dir, mixer, cb)
        env.load_state(state["gate_env"])
    if gate is None:
        gate = PPO("MlpPolicy", Monitor(env), seed=cfg.seed, device="cpu", verbose=0, gamma=cfg.algo.gamma,
                   n_steps=p.n_steps, batch_size=p.batch_size, n_epochs=p.n_epochs, learning_rate=p.learning_rate,
                   ent_coef=p.ent_coef, policy_kwargs={"net_arch": list(p.net_arch)})
    attach_mlflow_logger(gate, step_offset=offset)
    callbacks = [cb]
    if cfg.budget.checkpoint_every > 0:
        callbacks.append(CheckpointCallback(ckpt_dir, cfg.budget.checkpoint_every, run_id, cb, mixer, step_offset=offset,
                                            extra=lambda: {"phase": "gate", "gate_env": env.state(), **carry}))
    gate.learn(total_timesteps=steps - done, callback=callbacks, reset_num_timesteps=done == 0)
    return gate, env, cb


def train(cfg: DictConfig) -> dict:
    from prompted_explore.agents.callbacks import TrainingCallback
    from prompted_explore.agents.checkpoint import (
        CheckpointCallback,
        read_checkpoint,
        replay_metrics,
        restore,
    )
    from prompted_explore.agents.guided_sac import GuidedSAC
    from prompted_explore.agents.low_level_snapshot import SnapshotCallback, sac_phase_key
    from prompted_explore.envs.rendering import record_episode
    from prompted_explore.envs.scene import load_scene_dir
    from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary
    from prompted_explore.tracking.metric_buffer import BUFFER
    from prompted_explore.tracking.mlflow_store import flatten, import_mlflow, prepare_store

    check_consistency(cfg)
    out = Path(cfg.paths.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    mlflow = import_mlflow()
    exp_id = prepare_store(cfg.logger.tracking_uri, cfg.logger.experiment)
    resolved = OmegaConf.to_container(cfg, resolve=True)
    total = cfg.budget.total_steps
    ckpt_dir = out / "checkpoint"
    every = cfg.budget.checkpoint_every
    state = read_checkpoint(ckpt_dir)
    if not resume_wanted(cfg, out, state is not None):
        state = None
    elif state is None:
        raise FileNotFoundError(f"resume=true but there is no checkpoint in {ckpt_dir}")
    if state is not None:
        check_resume(out, cfg)  # the checkpoint continues only under the config that wrote it
    else:
        write_identity(out, cfg)
    BUFFER.drop()
    BUFFER.autocommit = every <= 0
    import os

    from prompted_explore.tracking.sweep import PARENT_ENV

    start = {"run_id": state["run_id"]} if state else {"experiment_id": exp_id, "run_name": cfg.run_name}
    tags = {"method": cfg.method, "seed": str(cfg.seed), "git_commit": git_commit(cfg.paths.root),
            "config_hash": config_hash(cfg)}
    if os.environ.get(PARENT_ENV) and state is None:
        tags["mlflow.parentRunId"] = os.environ[PARENT_ENV]  # a job of a sweep: child of its parent run
    with mlflow.start_run(**start) as run:
        if state is None:
            mlflow.log_params(flatten(resolved))
            mlflow.set_tags(tags)
            (out / "config.yaml").write_text(OmegaConf.to_yaml(resolved))
            mlflow.log_artifact(str(out / "config.yaml"))
            overrides = out / ".hydra" / "overrides.yaml"  # the command line that made this run
            if overrides.exists():
                mlflow.log_artifact(str(overrides))
        else:
            replay_metrics(ckpt_dir)
        snapshots = cfg.paths.get("low_level_snapshots")
        fork_step = int(total * cfg.gate.low_level_fraction)
        snap_dir = Path(snapshots) / sac_phase_key(cfg, fork_step, tags["git_commit"], VOLATILE) if snapshots else None
        if state is None and cfg.gate.enabled and not cfg.gate.low_level and snap_dir is not None:
            donor = fork_low_level(cfg, snap_dir, ckpt_dir, out, run.info.run_id, fork_step)
            if donor is not None:  # continue as a gate run resumed at the phase boundary
                mlflow.set_tag("low_level_forked_from", donor)
                state = read_checkpoint(ckpt_dir)
                replay_metrics(ckpt_dir)
        eval_env = build_env(cfg, training=False)
        mixer, proposer = build_mixer(cfg, out)
        env = None
        sources: dict = {}
        reached: dict = {}
        history: list = []
        gate_phase = state is not None and state.get("phase") == "gate"
        if cfg.gate.enabled and cfg.gate.low_level:
            low_level, low_steps = load_low_level(cfg.gate.low_level), 0
        elif gate_phase:  # the SAC phase is done: its model and what it counted are on disk
            import torch
            from stable_baselines3 import SAC

            torch.set_num_threads(cfg.algo.torch_threads)
            low_level, low_steps = SAC.load(out / "low_level.zip", device="cpu"), int(state["low_steps"])
        else:
            low_steps = int(total * cfg.gate.low_level_fraction) if cfg.gate.enabled else total
            env = build_env(cfg, training=True)
            cb = TrainingCallback(eval_env, cfg.budget.eval_every, cfg.budget.eval_episodes, cfg.budget.thresholds,
                                  cfg.seed, total, cfg.logger.log_every, cfg.logger.progress_bar, reached=reached)
            if state is not None:
                low_level, _ = restore(ckpt_dir, GuidedSAC, env, mixer, cb)
                attach_mlflow_logger(low_level)
                done = int(state["num_timesteps"])
            else:
                low_level, done = build_model(cfg, env, mixer), 0
            callbacks = [cb, CheckpointCallback(ckpt_dir, every, run.info.run_id, cb, mixer)] if every > 0 else [cb]
            if snap_dir is not None and not cfg.gate.enabled and done < fork_step < total:
                # this run's first fork_step steps are the gate method's SAC phase: leave them to share
                callbacks.append(SnapshotCallback(snap_dir, fork_step, run.info.run_id, cb, mixer, out / "proposals.jsonl"))
            low_level.learn(total_timesteps=low_steps - done, callback=callbacks, reset_num_timesteps=state is None)
            sources = dict(low_level.action_sources)
            history += cb.history
            low_level.save(out / ("low_level.zip" if cfg.gate.enabled else "model.zip"))
            metrics = BUFFER.take()
            if cfg.gate.enabled and every > 0:  # the phase boundary: a kill from here on resumes in the gate
                write_gate_boundary(cfg, ckpt_dir, run.info.run_id, low_steps, reached, mixer, sources, history, metrics)
            BUFFER.write(metrics)
        if cfg.gate.enabled:
            if gate_phase and not cfg.gate.low_level:
                sources, history = dict(state["sac_sources"]), list(state["sac_history"])
            carry = {"low_steps": low_steps, "sac_sources": dict(sources), "sac_history": list(history)}
            gate, gate_env, gcb = train_gate(cfg, low_level, mixer, eval_env, total - low_steps, low_steps, reached,
                                             run.info.run_id, ckpt_dir, state if gate_phase else None, carry)
            history += gcb.history
            BUFFER.commit()
            for k, v in gate_env.sources.items():
                sources[k] = sources.get(k, 0) + v
            gate.save(out / "model.zip")
            if (out / "low_level.zip").exists():
                mlflow.log_artifact(str(out / "low_level.zip"))
            from prompted_explore.agents.ppo_gate import GatePolicy

            policy = GatePolicy(gate, low_level)
        else:
            policy = lambda obs, info: low_level.predict(obs, deterministic=True)[0]  # noqa: E731
        # final evaluation: deterministic, LLM off, unshaped reward, seeded scenes + the shipped scene files
        scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
        summary, rows = evaluate_policy(policy, eval_env, cfg.budget.final_eval_episodes, cfg.seed, scenes)
        # final/* only: eval/* and train/* at the last step come from the periodic callbacks
        final = {f"final/{k.split('/', 1)[1]}": v for k, v in metrics_from_summary(summary).items()}
        final["final/llm_actions"] = float(sources.get("llm", 0))
        if mixer is not None and mixer.reasons:  # every answer of the run by reason (proposers.reason_kind)
            final.update({f"final/proposals/{k}": float(v) for k, v in sorted(mixer.reasons.items())})
            final["final/proposals_valid_rate"] = float(mixer.valid_rate())
            (out / "proposal_reasons.json").write_text(json.dumps(dict(sorted(mixer.reasons.items())), indent=1))
            mlflow.log_artifact(str(out / "proposal_reasons.json"))
        final["final/episodes"] = float(len(rows))
        BUFFER.write_missing([(k, v, total) for k, v in final.items()])  # once, even if a kill came after it
        import csv

        with (out / "final_eval.csv").open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=sorted({k for r in rows for k in r}))
            w.writeheader()
            w.writerows(rows)
        mlflow.log_artifact(str(out / "final_eval.csv"))
        (out / "eval_history.json").write_text(json.dumps(history, indent=1))
        mlflow.log_artifact(str(out / "eval_history.json"))
        mlflow.log_artifact(str(out / "model.zip"))
        if proposer is not None:
            proposer.close()
            if (out / "proposals.jsonl").exists():
                mlflow.log_artifact(str(out / "proposals.jsonl"))
        if cfg.logger.gif:
            from prompted_explore.envs.env import PushGraspEnv

            # the policy acts in its own action frame and observation scaling: render in that env
            env_cfg = {**OmegaConf.to_container(cfg.env, resolve=True), "scene_files": []}
            genv = PushGraspEnv(render_mode="rgb_array", config=env_cfg)
            record_episode(genv, policy, out / "episode.gif", seed=cfg.seed, options={"occlusion": "high"})
            genv.close()
            mlflow.log_artifact(str(out / "episode.gif"))
        if hasattr(mlflow, "flush_async_logging"):
            mlflow.flush_async_logging()
        result = {"run_id": run.info.run_id, "success_rate": summary["all"]["success_rate"],
                  "avg_steps": summary["all"]["avg_steps"], "action_sources": sources}
    if env is not None:
        env.close()
    eval_env.close()
    print(json.dumps(result))
    return result


@hydra.main(version_base="1.3", config_path="../../conf", config_name="train")
def main(cfg: DictConfig) -> float:
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    np.seterr(all="ignore")
    try:
        return float(train(cfg)["success_rate"])
    except Exception:
        # In a sweep a failing job is recorded (its MLflow run ends FAILED, the traceback is logged)
        # and the other jobs go on; a single run fails loudly.
        if HydraConfig.get().mode != RunMode.MULTIRUN:
            raise
        import logging
        import traceback

        logging.getLogger(__name__).error("job %s failed:\n%s", cfg.run_name, traceback.format_exc())
        return float("nan")


if __name__ == "__main__":
    main()
