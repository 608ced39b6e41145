"""What a run has done so far, as one typed JSON record, and the one atomic-directory writer.

A checkpoint (``agents.checkpoint``) and a SAC-phase snapshot (``agents.low_level_snapshot``) carry the
same ``RunState``: a snapshot *is* the run state of a SAC run at the gate method's phase boundary, so a
gate run that forks from it takes the record as its own boundary checkpoint (with its own run id)
instead of re-assembling one. Both are written through ``atomic_dir``: the new directory is built
beside the old one and swapped in by two renames, and ``recover_dir`` undoes a kill between them.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

SAC, GATE = "sac", "gate"


def empty_callback() -> dict:
    """A TrainingCallback's state before its first step (thresholds reached, eval history, recent episodes)."""
    return {"reached": {}, "history": [], "recent": []}


@dataclass(frozen=True)
class RunState:
    """The run's progress; ``to_json``/``from_json`` are the checkpoint's ``state.json``."""

    run_id: str
    phase: str = SAC  # the phase the run is in: "sac" (guided SAC) or "gate" (the PPO gate)
    num_timesteps: int = 0  # env steps of the method
    phase_timesteps: int = 0  # env steps of the current phase (0: at the start of the gate phase)
    callback: dict = field(default_factory=empty_callback)  # TrainingCallback.state()
    mixer: dict | None = None  # EpsilonGreedyMixer.state(): its RNG, counters and answer reasons
    low_steps: int = 0  # gate method: env steps its SAC low level was trained for
    sac_sources: dict = field(default_factory=dict)  # gate method: where the SAC phase's actions came from
    sac_history: list = field(default_factory=list)  # gate method: the SAC phase's evaluations
    gate_env: dict | None = None  # gate phase: dual variable, env-step counter, action sources

    def __post_init__(self) -> None:
        if self.phase not in (SAC, GATE) or not isinstance(self.run_id, str):
            raise ValueError(f"not a run state: phase {self.phase!r}, run_id {self.run_id!r}")

    @classmethod
    def boundary(cls, run_id: str, step: int, reached: dict, history: list, sources: dict,
                 mixer: dict | None) -> RunState:
        """The state at the end of the gate method's SAC phase: the gate starts with an empty callback
        (it carries the thresholds reached) and the SAC phase's counts and evaluations kept aside."""
        return cls(run_id=run_id, phase=GATE, num_timesteps=step, phase_timesteps=0,
                   callback={**empty_callback(), "reached": {str(k): v for k, v in reached.items()}}, mixer=mixer,
                   low_steps=step, sac_sources=dict(sources), sac_history=list(history))

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_json(cls, text: str) -> RunState:
        """Parse a state record; ValueError on anything that is not one (unknown keys are ignored)."""
        data = json.loads(text)
        if not isinstance(data, dict):
            raise ValueError("a run state is a JSON object")
        try:
            return cls(**{f.name: data[f.name] for f in fields(cls) if f.name in data})
        except TypeError as err:  # a required field is missing
            raise ValueError(str(err)) from err

    def with_run(self, run_id: str) -> RunState:
        return replace(self, run_id=run_id)


@contextmanager
def atomic_dir(directory: Path) -> Iterator[Path]:
    """Fill the yielded temporary directory; on success it replaces ``directory`` whole."""
    directory = Path(directory)
    tmp = directory.with_name(directory.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    yield tmp
    old = directory.with_name(directory.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if directory.exists():
        directory.rename(old)
    tmp.rename(directory)
    shutil.rmtree(old, ignore_errors=True)


def recover_dir(directory: Path) -> Path:
    """After a kill between ``atomic_dir``'s two renames, put the previous directory back."""
    directory = Path(directory)
    old = directory.with_name(directory.name + ".old")
    if not directory.exists() and old.exists():
        old.rename(directory)
    return directory
