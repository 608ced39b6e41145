"""Checkpoints of a run: the model (and the replay buffer for SAC), the global RNG state, the typed run
state (``agents.run_state.RunState``: counters, callback and mixer state, MLflow run id) and the
interval's metrics, written atomically every N env steps. This module is the checkpoint's format; the
protocol around it (the metrics go to MLflow only after the checkpoint that carries them is on disk,
tracking.metric_buffer) is the run recorder's (run.recorder)."""

from __future__ import annotations

import json
import pickle
import random
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from prompted_explore.agents.run_state import RunState, atomic_dir, recover_dir
from prompted_explore.core.run_files import MODEL, PROPOSALS

STATE = "state.json"
METRICS = "metrics.json"  # the interval's metrics, replayed on resume if MLflow lacks them
RNG = "rng.pkl"
PROPOSAL_BYTES = "proposals.bytes"  # length of the run's proposals.jsonl when the checkpoint was written


def rng_state() -> dict:
    # SB3 seeds (and samples from) the global generators; our own code never does, but a resumed run
    # must continue them where they were.
    return {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}  # noqa: NPY002


def set_rng_state(state: dict) -> None:
    torch.set_rng_state(state["torch"])
    np.random.set_state(state["numpy"])  # noqa: NPY002
    random.setstate(state["python"])


class CheckpointCallback(BaseCallback):
    """Every ``every`` env steps of the method: ``save(state, model)`` (the run recorder's checkpoint, which
    writes it and then commits the interval's metrics).

    ``state_at(phase_steps)`` is the phase's run state after that many of its own steps; ``step_offset``
    the env steps an earlier phase already spent (the gate's SAC low level), so the interval counts
    the method's env steps.
    """

    def __init__(self, save: Callable[[RunState, object], None], every: int, state_at: Callable[[int], RunState],
                 step_offset: int = 0) -> None:
        super().__init__()
        self.save = save
        self.every = every
        self.state_at = state_at
        self.step_offset = step_offset

    def _on_step(self) -> bool:
        if self.every > 0 and (self.step_offset + self.num_timesteps) % self.every == 0:
            self.save(self.state_at(self.num_timesteps), self.model)
        return True


def write_checkpoint(directory: Path, state: RunState, model=None, metrics: list | None = None) -> None:
    """Atomically replace ``directory`` with a checkpoint. ``model`` is None at a phase boundary (the
    phase's model is saved beside the checkpoint); ``metrics`` are the (key, value, step) triples
    logged since the previous checkpoint."""
    with atomic_dir(directory) as tmp:
        if model is not None:
            model.save(tmp / MODEL)
            if isinstance(model, OffPolicyAlgorithm):
                model.save_replay_buffer(tmp / "replay.pkl")
        with (tmp / RNG).open("wb") as f:
            pickle.dump({"rng": rng_state()}, f)
        (tmp / METRICS).write_text(json.dumps(list(metrics or [])))
        log = directory.parent / PROPOSALS
        if log.exists():
            (tmp / PROPOSAL_BYTES).write_text(str(log.stat().st_size))
        (tmp / STATE).write_text(state.to_json())


def read_checkpoint(directory: Path) -> RunState | None:
    """The checkpoint's run state, or None when there is none. A kill between the checkpoint's two
    renames leaves the previous one, which is put back (its successor's interval is regenerated)."""
    path = recover_dir(directory) / STATE
    if not path.exists():
        return None
    try:
        state = RunState.from_json(path.read_text())
    except ValueError as err:
        raise ValueError(f"{path} is not a checkpoint of this project ({err}); move the folder aside to start afresh") from err
    if state.mixer is None and (path.parent / RNG).exists():  # written before the mixer state moved into state.json
        with (path.parent / RNG).open("rb") as f:
            state = replace(state, mixer=pickle.load(f).get("mixer"))
    return state


def checkpoint_metrics(directory: Path) -> list[tuple[str, float, int]]:
    """The (key, value, step) triples the checkpoint carries: the interval before it, replayed on resume
    where MLflow lacks them (the run was killed between the checkpoint and its MLflow write)."""
    path = Path(directory) / METRICS
    return [tuple(m) for m in json.loads(path.read_text())] if path.exists() else []


def rewind_proposals(directory: Path) -> Path | None:
    """On resume: the proposal records written after the checkpoint are proposed again by the resumed
    run (same steps, same mixer state), and the log appends — so cut the log back to its length at the
    checkpoint and keep the cut tail beside it (``proposals.jsonl.after-checkpoint-<n>``), never lose it.
    Returns the tail's file, or None when there was nothing to cut."""
    mark, log = Path(directory) / PROPOSAL_BYTES, Path(directory).parent / PROPOSALS
    if not mark.exists() or not log.exists() or log.stat().st_size <= (size := int(mark.read_text())):
        return None
    n = 1
    while (tail := log.with_name(f"{PROPOSALS}.after-checkpoint-{n}")).exists():
        n += 1
    with log.open("rb+") as f:
        f.seek(size)
        tail.write_bytes(f.read())
        f.truncate(size)
    return tail


def restore_model(directory: Path, model_cls, env):
    """The checkpoint's model (with its replay buffer, if off-policy) and the global RNG state it saw."""
    directory = Path(directory)
    model = model_cls.load(directory / MODEL, env=env, device="cpu")
    if (directory / "replay.pkl").exists():
        model.load_replay_buffer(directory / "replay.pkl")
    with (directory / RNG).open("rb") as f:
        set_rng_state(pickle.load(f)["rng"])
    return model


def continue_from(state: RunState, mixer, training_cb) -> None:
    """Put the mixer and the training callback where ``state`` left them."""
    if mixer is not None and state.mixer is not None:
        mixer.load_state(state.mixer)
    training_cb.load_state(state.callback)
