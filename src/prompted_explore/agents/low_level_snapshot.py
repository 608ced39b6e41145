"""Share the PPO gate's SAC phase with the guided SAC run it duplicates.

The gate method trains its SAC low level on the first ``gate.low_level_fraction`` of the budget
exactly as ``llm_sac_shaping`` trains on its whole budget (same env, shaping, guidance, proposer,
SAC hyperparameters and seed), so the two runs are one seeded trajectory up to that step. A SAC run
that passes that step leaves a *snapshot* — the low level's weights after that step's update, its
proposal records, and the run state the gate method has at its phase boundary (``RunState.boundary``:
eval history, thresholds reached, action counts, mixer state) — under ``paths.low_level_snapshots``,
keyed on everything that determines the SAC phase (``sac_phase_key``). A gate run with the same key,
started after its donor has FINISHED in the same MLflow store, starts from the snapshot instead of
retraining (``run.phases.ForkedSac``): it copies the donor's metrics up to that step into its own run,
takes the snapshot's state as its own boundary checkpoint and trains the gate
(``tests/test_low_level_snapshot.py`` checks that a forked run's metrics equal an unforked one's).
Without a finished donor it trains the SAC phase itself.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

from omegaconf import DictConfig, OmegaConf
from stable_baselines3.common.callbacks import BaseCallback

from prompted_explore.agents.run_state import RunState, atomic_dir
from prompted_explore.core.run_environment import llama_cpu_features, package_versions
from prompted_explore.core.run_files import LOW_LEVEL, PROPOSALS
from prompted_explore.core.run_identity import hash_identity

STATE = "snapshot.json"
MODEL = LOW_LEVEL  # a snapshot holds the low level and the proposal records up to its boundary


def _this_llama_build() -> str:
    return f"{package_versions()['llama-cpp-python']} | {llama_cpu_features()}"


def sac_phase_key(cfg: DictConfig, step: int, commit: str, volatile: tuple[str, ...],
                  llama_build: str | None = None) -> str:
    """What determines a SAC phase of ``step`` env steps: the run's config without the volatile keys,
    the method's name, the gate and the gate's PPO hyperparameters, plus the step and the code — the commit
    and the llama.cpp build (``llama_build``, this install's by default): two installs at one commit whose
    kernels round differently give the embedded model other answers, hence another SAC phase."""
    kept = OmegaConf.create({k: cfg[k] for k in cfg if k not in (*volatile, "method", "gate")})
    kept = OmegaConf.merge(kept, {})  # a detached copy: interpolations resolve within it
    data = OmegaConf.to_container(kept, resolve=True)
    data["algo"] = {k: v for k, v in data["algo"].items() if k not in ("name", "ppo")}
    data["sac_phase_steps"] = int(step)
    data["commit"] = commit
    data["llama_build"] = llama_build if llama_build is not None else _this_llama_build()
    return hash_identity(data)  # config_hash's recipe


class SnapshotCallback(BaseCallback):
    """In a SAC run: at env step ``step`` record the run state; one step later (the weights after
    ``step``'s gradient update, which SB3 applies after the step's callbacks) write the snapshot."""

    def __init__(self, directory: Path, step: int, run_id: str, training_cb, mixer, proposals: Path) -> None:
        super().__init__()
        self.dir = Path(directory)
        self.step = step
        self.run_id = run_id
        self.training_cb = training_cb
        self.mixer = mixer
        self.proposals = Path(proposals)
        self._state: RunState | None = None

    def _on_step(self) -> bool:
        if self.num_timesteps == self.step:
            # a deep copy of everything, through JSON: the live objects go on changing
            self._state = RunState.from_json(RunState.boundary(
                self.run_id, self.step, self.training_cb.reached, self.training_cb.history, self.model.action_sources,
                self.mixer.state() if self.mixer is not None else None).to_json())
        elif self.num_timesteps == self.step + 1 and self._state is not None:
            with atomic_dir(self.dir) as tmp:
                self.model.save(tmp / MODEL)
                if self.proposals.exists():
                    shutil.copyfile(self.proposals, tmp / PROPOSALS)
                (tmp / STATE).write_text(self._state.to_json())
            self._state = None
        return True


def find_snapshot(directory: Path, client) -> RunState | None:
    """The snapshot's run state (its ``run_id`` is the donor's) if the snapshot is whole and its donor
    has FINISHED in ``client``'s store, else None (the gate then trains its own SAC phase; nothing is lost)."""
    path = Path(directory) / STATE
    if not path.exists():
        return None
    try:
        snap = RunState.from_json(path.read_text())
        if not (Path(directory) / MODEL).exists():
            raise ValueError(f"no {MODEL}")
    except (OSError, ValueError) as err:
        logging.getLogger(__name__).warning("ignoring low-level snapshot %s (%s): training the SAC phase", directory, err)
        return None
    try:
        status = client.get_run(snap.run_id).info.status
    except Exception:  # noqa: BLE001 - another store, or a deleted run: train the phase here
        return None
    return snap if status == "FINISHED" else None


def donor_metrics(client, run_id: str, last_step: int) -> list[tuple[str, float, int]]:
    """The donor's (key, value, step) metrics up to and including ``last_step``."""
    keys = client.get_run(run_id).data.metrics.keys()
    return sorted((m.key, float(m.value), int(m.step)) for k in keys for m in client.get_metric_history(run_id, k)
                  if m.step <= last_step)
