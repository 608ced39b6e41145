"""Opening a run: the output folder, the resume decision, the MLflow run and what every phase shares.

``open_run`` decides once, before any phase, whether this run continues a checkpoint (``resume``:
false | true | auto, checked against the identity the run recorded at its start, ``run_identity``), opens
or continues its MLflow run, and builds the evaluation env and the guidance mixer. The phases then
receive one ``RunContext`` instead of a long parameter list.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from omegaconf import DictConfig

from prompted_explore.agents.callbacks import Monitoring
from prompted_explore.agents.checkpoint import read_checkpoint, rewind_proposals
from prompted_explore.agents.low_level_snapshot import PROPOSALS, find_snapshot, sac_phase_key
from prompted_explore.agents.run_state import RunState
from prompted_explore.core import cpu_pin
from prompted_explore.core.cpu_share import busy_job, thread_share
from prompted_explore.core.run_environment import TAG_PREFIX, as_tags, git_commit
from prompted_explore.core.run_files import CHECKPOINT
from prompted_explore.core.run_identity import (
    VOLATILE,
    check_resume,
    config_hash,
    is_guided,
    resume_wanted,
    write_identity,
)
from prompted_explore.run.builders import build_env, build_mixer
from prompted_explore.run.recorder import RunRecorder, recording
from prompted_explore.run.seeds import RunSeeds
from prompted_explore.tracking.mlflow_store import prepare_store
from prompted_explore.tracking.sweep import PARENT_ENV

log = logging.getLogger(__name__)


@dataclass
class RunContext:
    """What the phases of one run share. ``resumed`` is the checkpoint this run continues (None for a
    fresh run); ``reached`` maps success thresholds to the env step that first reached them, across phases."""

    cfg: DictConfig
    recorder: RunRecorder  # the output folder, the MLflow run, the metrics and checkpoints
    commit: str
    eval_env: object
    mixer: object | None
    proposer: object | None
    resumed: RunState | None
    reached: dict = field(default_factory=dict)
    closing: list = field(default_factory=list)  # envs a phase opened, closed with the run

    @property
    def out(self) -> Path:
        return self.recorder.out

    @property
    def run_id(self) -> str:
        return self.recorder.run_id

    @property
    def ckpt_dir(self) -> Path:
        return self.recorder.ckpt_dir

    @property
    def total_steps(self) -> int:
        return int(self.cfg.budget.total_steps)

    @property
    def gate_boundary(self) -> int:
        """The env step at which the gate method's SAC phase ends."""
        return int(self.total_steps * self.cfg.gate.low_level_fraction)

    def monitoring(self) -> Monitoring:
        """What the training callbacks evaluate and log, from ``budget`` and ``logger``."""
        b, lg = self.cfg.budget, self.cfg.logger
        return Monitoring(b.eval_every, b.eval_episodes, tuple(b.thresholds), RunSeeds.of(self.cfg.seed).evaluation,
                          self.cfg.eval_set.seed_offset, self.total_steps, lg.log_every, lg.progress_bar, b.eval_early_every, b.eval_early_until)

    def snapshot_dir(self) -> Path | None:
        """Where the SAC phase shared by the gate method and llm_sac_shaping of this seed is kept."""
        root = self.cfg.paths.get("low_level_snapshots")
        return Path(root) / sac_phase_key(self.cfg, self.gate_boundary, self.commit, VOLATILE) if root else None

    def donor_snapshot(self) -> RunState | None:
        """The boundary state of a FINISHED SAC run of the same SAC phase (see agents.low_level_snapshot)."""
        snap_dir = self.snapshot_dir()
        return find_snapshot(snap_dir, self.recorder.client) if snap_dir else None

    def write_boundary(self, state: RunState, metrics: list) -> None:
        """The end of the gate method's SAC phase (see RunRecorder.boundary)."""
        self.recorder.boundary(state, metrics, checkpointing=self.cfg.budget.checkpoint_every > 0)

    def mixer_state(self) -> dict | None:
        return self.mixer.state() if self.mixer is not None else None


def _resume_decision(cfg: DictConfig, out: Path) -> RunState | None:
    state = read_checkpoint(out / CHECKPOINT)
    if not resume_wanted(cfg, out, state is not None):
        state = None
    elif state is None:
        raise FileNotFoundError(f"resume=true but there is no checkpoint in {out / CHECKPOINT}")
    if state is not None:
        check_resume(out, cfg)  # the checkpoint continues only under the config that wrote it
        rewind_proposals(out / CHECKPOINT)  # the records after it are proposed again
    else:
        write_identity(out, cfg)
        _set_aside_stale_records(out)
    return state


def _set_aside_stale_records(out: Path) -> Path | None:
    """A fresh run in a folder that holds an earlier attempt's proposal records (a run killed before
    its first checkpoint, or one under another config): the log appends, so those records would open
    this run's file. Rename them aside (``proposals.jsonl.stale-<n>``), never delete them."""
    old = out / PROPOSALS
    if not old.exists():
        return None
    n = 1
    while (aside := out / f"{PROPOSALS}.stale-{n}").exists():
        n += 1
    old.rename(aside)
    log.warning("%s held an earlier attempt's proposal records; kept as %s", old, aside.name)
    return aside


def _embedded_threads(cfg: DictConfig) -> dict[str, str]:
    """How many threads the embedded model of a guided run gets at its start (its share of the CPUs for auto, else
    its configured count capped at that share, cpu_share.thread_share; the share follows the machine's other jobs
    from call to call, and each call's count is in proposals.jsonl): the answers do not depend on it (measured,
    docs/reproducibility.md), its speed does."""
    emb = cfg.proposer.get("embedded")
    if emb is None or not is_guided(cfg.guidance) or not str(cfg.proposer.get("model", "")).startswith("embedded/"):
        return {}
    return {"embedded_threads": str(thread_share(emb.n_threads))}


def _check_environment_on_resume(rec: RunRecorder, now: dict[str, str]) -> None:
    """A resumed run continues under the environment it started in, or says what changed: its first
    segment's ``runtime.*`` tags stay; the differences are logged and tagged ``runtime_resumed.*``."""
    was = {k: v for k, v in rec.tags().items() if k.startswith(TAG_PREFIX)}
    changed = {k: v for k, v in now.items() if k in was and was[k] != v}
    if changed:
        log.warning("run %s resumes in another environment: %s", rec.run_id,
                    ", ".join(f"{k}: {was[k]} -> {v}" for k, v in changed.items()))
        rec.set_tags({"runtime_resumed." + k[len(TAG_PREFIX):]: v for k, v in changed.items()})


@contextmanager
def open_run(cfg: DictConfig) -> Iterator[RunContext]:
    """Decide fresh or resumed, open the MLflow run (a sweep's job as a child of the sweep's run),
    build what the phases share; close the envs and end the MLflow run at the end. A tracking server
    that does not answer fails before anything else (``prepare_store``); one that stops answering
    mid-run ends the run with ``TrackingServerLost`` (see ``run.recorder.recording``, tracking.metric_buffer)."""
    cpu_pin.verify()  # torch and numpy on the pinned code paths, or no run at all
    exp_id = prepare_store(cfg.logger.tracking_uri, cfg.logger.experiment)
    out = Path(cfg.paths.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    resumed = _resume_decision(cfg, out)
    commit = git_commit(cfg.paths.root)
    tags = {"method": cfg.method, "seed": str(cfg.seed), "git_commit": commit, "config_hash": config_hash(cfg)}
    if os.environ.get(PARENT_ENV) and resumed is None:
        tags["mlflow.parentRunId"] = os.environ[PARENT_ENV]  # a job of a sweep: child of its parent run
    # busy_job: while it runs, this run takes a core in every embedded model's share (core/cpu_share)
    with busy_job(), recording(cfg, exp_id, resumed, tags) as rec:
        runtime = as_tags()
        if resumed is None:
            rec.record_start(cfg, {**runtime, **_embedded_threads(cfg)})
        else:
            _check_environment_on_resume(rec, runtime)
            rec.replay_checkpoint()
        eval_env = build_env(cfg, training=False)
        mixer, proposer = build_mixer(cfg, out)
        ctx = RunContext(cfg, rec, commit, eval_env, mixer, proposer, resumed)
        try:
            yield ctx
        finally:
            for env in (*ctx.closing, eval_env):
                env.close()
