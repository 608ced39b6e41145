"""Checkpoints of a SAC run (model, replay buffer, guidance schedule/mixer and RNG state, callback
state, MLflow run id), written atomically every N env steps; metrics are committed to MLflow only
after the checkpoint that covers them is on disk (see tracking.metric_buffer)."""

from __future__ import annotations

import json
import pickle
import random
import shutil
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback

from prompted_explore.tracking.metric_buffer import BUFFER

STATE = "state.json"


def rng_state() -> dict:
    # SB3 seeds (and samples from) the global generators; our own code never does, but a resumed run
    # must continue them where they were.
    return {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}  # noqa: NPY002


def set_rng_state(state: dict) -> None:
    torch.set_rng_state(state["torch"])
    np.random.set_state(state["numpy"])  # noqa: NPY002
    random.setstate(state["python"])


class CheckpointCallback(BaseCallback):
    def __init__(self, directory: Path, every: int, run_id: str, training_cb, mixer=None) -> None:
        super().__init__()
        self.dir = Path(directory)
        self.every = every
        self.run_id = run_id
        self.training_cb = training_cb
        self.mixer = mixer

    def _on_step(self) -> bool:
        if self.every > 0 and self.num_timesteps % self.every == 0:
            self.save()
            BUFFER.commit()  # only now: a kill before this loses the interval, never duplicates it
        return True

    def save(self) -> None:
        tmp = self.dir.with_name(self.dir.name + ".tmp")
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        self.model.save(tmp / "model.zip")
        self.model.save_replay_buffer(tmp / "replay.pkl")
        with (tmp / "rng.pkl").open("wb") as f:
            pickle.dump({"rng": rng_state(), "mixer": self.mixer.state() if self.mixer else None}, f)
        (tmp / STATE).write_text(json.dumps({
            "num_timesteps": self.num_timesteps, "run_id": self.run_id, "callback": self.training_cb.state(),
        }))
        old = self.dir.with_name(self.dir.name + ".old")
        shutil.rmtree(old, ignore_errors=True)
        if self.dir.exists():
            self.dir.rename(old)
        tmp.rename(self.dir)
        shutil.rmtree(old, ignore_errors=True)


def read_checkpoint(directory: Path) -> dict | None:
    path = Path(directory) / STATE
    if not path.exists():
        return None
    return json.loads(path.read_text())


def restore(directory: Path, model_cls, env, mixer, training_cb):
    """Load model + replay buffer and restore mixer, RNG and callback state from a checkpoint."""
    directory = Path(directory)
    state = read_checkpoint(directory)
    model = model_cls.load(directory / "model.zip", env=env, device="cpu")
    model.load_replay_buffer(directory / "replay.pkl")
    model.mixer = mixer
    with (directory / "rng.pkl").open("rb") as f:
        extra = pickle.load(f)
    set_rng_state(extra["rng"])
    if mixer is not None and extra["mixer"] is not None:
        mixer.load_state(extra["mixer"])
    training_cb.load_state(state["callback"])
    return model, state
