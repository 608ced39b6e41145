"""Checkpoints of a run (model, replay buffer for SAC, guidance schedule/mixer and RNG state, callback
state, MLflow run id, and the interval's metrics), written atomically every N env steps; the metrics
go to MLflow only after the checkpoint that carries them is on disk (see tracking.metric_buffer)."""

from __future__ import annotations

import json
import pickle
import random
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from prompted_explore.tracking.metric_buffer import BUFFER

STATE = "state.json"
METRICS = "metrics.json"  # the interval's metrics, replayed on resume if MLflow lacks them


def rng_state() -> dict:
    # SB3 seeds (and samples from) the global generators; our own code never does, but a resumed run
    # must continue them where they were.
    return {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}  # noqa: NPY002


def set_rng_state(state: dict) -> None:
    torch.set_rng_state(state["torch"])
    np.random.set_state(state["numpy"])  # noqa: NPY002
    random.setstate(state["python"])


class CheckpointCallback(BaseCallback):
    """Every ``every`` env steps of the method: write a checkpoint, then commit the buffered metrics.

    ``step_offset`` is the env steps an earlier phase already spent (the gate's SAC low level), so the
    interval counts the method's env steps; ``extra`` adds phase-specific state (the gate's dual
    variable and counters) to the checkpoint.
    """

    def __init__(self, directory: Path, every: int, run_id: str, training_cb, mixer=None, step_offset: int = 0,
                 extra: Callable[[], dict] | None = None) -> None:
        super().__init__()
        self.dir = Path(directory)
        self.every = every
        self.run_id = run_id
        self.training_cb = training_cb
        self.mixer = mixer
        self.step_offset = step_offset
        self.extra = extra

    def _on_step(self) -> bool:
        if self.every > 0 and (self.step_offset + self.num_timesteps) % self.every == 0:
            metrics = BUFFER.take()
            self.save(metrics)
            BUFFER.write(metrics)  # only now; a kill in between is repaired on resume (replay_metrics)
        return True

    def save(self, metrics: list | None = None) -> None:
        write_checkpoint(self.dir, self.model, self.run_id, self.step_offset + self.num_timesteps, self.num_timesteps,
                         self.training_cb.state(), self.mixer, self.extra() if self.extra else {}, metrics)


def write_checkpoint(directory: Path, model, run_id: str, env_steps: int, phase_steps: int, callback_state: dict,
                     mixer=None, extra: dict | None = None, metrics: list | None = None) -> None:
    """Atomically replace ``directory`` with a checkpoint. ``model`` may be None (a phase boundary);
    ``metrics`` are the (key, value, step) triples logged since the previous checkpoint."""
    directory = Path(directory)
    tmp = directory.with_name(directory.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    if model is not None:
        model.save(tmp / "model.zip")
        if isinstance(model, OffPolicyAlgorithm):
            model.save_replay_buffer(tmp / "replay.pkl")
    with (tmp / "rng.pkl").open("wb") as f:
        pickle.dump({"rng": rng_state(), "mixer": mixer.state() if mixer else None}, f)
    (tmp / METRICS).write_text(json.dumps(list(metrics or [])))
    (tmp / STATE).write_text(json.dumps({
        "num_timesteps": env_steps, "phase_timesteps": phase_steps, "run_id": run_id, "callback": callback_state,
        "phase": "sac", **(extra or {}),
    }))
    old = directory.with_name(directory.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if directory.exists():
        directory.rename(old)
    tmp.rename(directory)
    shutil.rmtree(old, ignore_errors=True)


def read_checkpoint(directory: Path) -> dict | None:
    directory = Path(directory)
    old = directory.with_name(directory.name + ".old")
    if not directory.exists() and old.exists():  # killed between write_checkpoint's two renames
        old.rename(directory)  # the previous checkpoint; its successor's interval is regenerated
    path = directory / STATE
    if not path.exists():
        return None
    return json.loads(path.read_text())


def replay_metrics(directory: Path) -> int:
    """On resume, in the continued MLflow run: write the checkpoint's interval metrics that MLflow
    lacks (the run was killed between the checkpoint and its MLflow write); returns how many."""
    path = Path(directory) / METRICS
    if not path.exists():
        return 0
    return BUFFER.write_missing([tuple(m) for m in json.loads(path.read_text())])


def restore_run_state(directory: Path, mixer, training_cb) -> dict:
    """Restore RNG, mixer and callback state from a checkpoint; returns its state.json."""
    directory = Path(directory)
    state = read_checkpoint(directory)
    with (directory / "rng.pkl").open("rb") as f:
        extra = pickle.load(f)
    set_rng_state(extra["rng"])
    if mixer is not None and extra["mixer"] is not None:
        mixer.load_state(extra["mixer"])
    training_cb.load_state(state["callback"])
    return state


def restore(directory: Path, model_cls, env, mixer, training_cb):
    """Load the model (and its replay buffer, if off-policy), then the run state, from a checkpoint."""
    directory = Path(directory)
    model = model_cls.load(directory / "model.zip", env=env, device="cpu")
    if (directory / "replay.pkl").exists():
        model.load_replay_buffer(directory / "replay.pkl")
    if hasattr(model, "mixer"):
        model.mixer = mixer
    state = restore_run_state(directory, mixer, training_cb)
    return model, state
