"""The run recorder: everything a run writes goes through one object handed to the phases.

``RunRecorder`` owns the run's output folder (its file names are ``run_files``'), its MLflow run (an explicit
client and run id: nothing in ``run/`` or ``agents/`` relies on MLflow's implicit active run), its metric
buffer and the checkpoint write-ahead protocol (tracking.metric_buffer): a checkpoint carries the interval's
metrics and is on disk before they go to MLflow, so a kill anywhere loses none and logs none twice.

``recording`` opens the MLflow run (a new one, or the checkpoint's on resume) and ends it FINISHED or FAILED;
a tracking server that stops answering ends it with ``TrackingServerLost`` and the way on, after one short
try instead of MLflow's minutes of retries.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from prompted_explore.agents.checkpoint import checkpoint_metrics, read_checkpoint, write_checkpoint
from prompted_explore.agents.run_state import RunState
from prompted_explore.core.run_files import CHECKPOINT, CONFIG, EPISODE_GIF, EVAL_HISTORY, FINAL_EVAL, MODEL
from prompted_explore.tracking.metric_buffer import MetricBuffer, Triple
from prompted_explore.tracking.mlflow_store import (
    TrackingServerLost,
    flatten,
    import_mlflow,
    is_server,
    masked_uri,
    server_answers,
    short_http,
)


@dataclass
class RunRecorder:
    """One run's output folder, MLflow run and metric buffer."""

    out: Path
    client: object  # mlflow.MlflowClient of the run's store
    run_id: str
    buffer: MetricBuffer

    @property
    def ckpt_dir(self) -> Path:
        return self.out / CHECKPOINT

    def path(self, name: str) -> Path:
        """A file of the run's folder (``name`` from run_files)."""
        return self.out / name

    # metrics -------------------------------------------------------------------------------------------
    def log(self, metrics: dict, step: int) -> None:
        """Buffer metrics at an env step; they reach MLflow at the next commit point."""
        self.buffer.log(metrics, step)

    def take(self) -> list[Triple]:
        return self.buffer.take()

    def write(self, metrics: list[Triple]) -> None:
        self.buffer.write(metrics)

    def commit(self) -> None:
        self.buffer.commit()

    def write_missing(self, metrics: list[Triple]) -> int:
        return self.buffer.write_missing(metrics)

    # checkpoints (the write-ahead protocol) ----------------------------------------------------------
    def checkpoint(self, state: RunState, model) -> None:
        """A checkpoint with the interval's metrics in it, then those metrics to MLflow (only now: a kill in
        between is repaired on resume by ``replay_checkpoint``)."""
        metrics = self.take()
        write_checkpoint(self.ckpt_dir, state, model, metrics)
        self.write(metrics)

    def boundary(self, state: RunState, metrics: list[Triple], checkpointing: bool) -> None:
        """The end of the gate method's SAC phase: checkpoint it (a kill from here on resumes in the gate),
        then write its metrics."""
        if checkpointing:
            write_checkpoint(self.ckpt_dir, state, None, metrics)
        self.write(metrics)

    def replay_checkpoint(self) -> int:
        """On resume: the checkpoint's interval metrics MLflow lacks (a kill between checkpoint and write)."""
        return self.write_missing(checkpoint_metrics(self.ckpt_dir))

    # params, tags, artifacts ----------------------------------------------------------------------------
    def record_start(self, cfg: DictConfig, tags: dict) -> None:
        """A fresh run's params, tags, resolved config and command line."""
        resolved = OmegaConf.to_container(cfg, resolve=True)
        params = [import_mlflow().entities.Param(k, str(v)) for k, v in flatten(resolved).items()]
        for i in range(0, len(params), 100):  # MLflow's batch limit for params
            self.client.log_batch(self.run_id, params=params[i : i + 100])
        self.set_tags(tags)
        self.path(CONFIG).write_text(OmegaConf.to_yaml(resolved))
        self.log_artifact(CONFIG)
        overrides = self.out / ".hydra" / "overrides.yaml"  # the command line that made this run
        if overrides.exists():
            self.client.log_artifact(self.run_id, str(overrides))

    def set_tags(self, tags: dict) -> None:
        tags = [import_mlflow().entities.RunTag(k, str(v)) for k, v in tags.items()]
        for i in range(0, len(tags), 100):  # MLflow's batch limit for tags
            self.client.log_batch(self.run_id, tags=tags[i : i + 100])

    def tags(self) -> dict[str, str]:
        return dict(self.client.get_run(self.run_id).data.tags)

    def log_artifact(self, name: str | Path) -> None:
        """A file of the run's folder (a run_files name, or a path inside the folder) as an artifact."""
        self.client.log_artifact(self.run_id, str(self.out / name))

    def where_to_look(self, tracking_uri: str) -> str:
        """What a newcomer reads at the end of ``make train``: the run folder, its GIF, the MLflow run's page."""
        try:  # the run is over: a server gone by now must not turn a finished run into a failure
            page = f"#/experiments/{self.client.get_run(self.run_id).info.experiment_id}/runs/{self.run_id}"
        except Exception:  # noqa: BLE001
            page = f"(run {self.run_id}; the store did not answer for its page)"
        if is_server(tracking_uri):
            link = f"{masked_uri(tracking_uri).rstrip('/')}/{page}"
        else:
            link = (f"http://127.0.0.1:5000/{page}  (serve the store first: make mlflow-ui, or "
                    f"mlflow ui --backend-store-uri {masked_uri(tracking_uri)})")
        lines = [f"run folder:  {self.out}  ({FINAL_EVAL}, {EVAL_HISTORY}, {MODEL}, {CONFIG})"]
        if self.path(EPISODE_GIF).exists():
            lines.append(f"episode GIF: {self.path(EPISODE_GIF)}")
        lines.append(f"MLflow run:  {link}")
        return "\n".join(lines)

    def write_json(self, name: str, data) -> Path:
        path = self.path(name)
        path.write_text(json.dumps(data, indent=1))
        return path


def _lost_message(cfg: DictConfig, out: Path, run_id: str, err: BaseException) -> str:
    """What a user needs when the server dropped: where the unsent metrics are, and the command."""
    state = read_checkpoint(out / CHECKPOINT) if cfg.budget.checkpoint_every > 0 else None
    why = masked_uri(str(err)).splitlines()[0] if str(err) else ""
    why = why if len(why) <= 240 else why[:240] + " ..."
    head = (f"MLflow tracking server {masked_uri(cfg.logger.tracking_uri)} stopped answering during run "
            f"{cfg.run_name} (MLflow run {run_id}; {type(err).__name__}: {why}). ")
    if state is None:
        why_none = "writes no checkpoints (budget.checkpoint_every=0)" if cfg.budget.checkpoint_every <= 0 else \
            "had written no checkpoint yet"
        return head + f"This run {why_none}: run it again once the server answers."
    return head + (f"Every metric the server did not get is in the checkpoint {out / CHECKPOINT} (env step "
                   f"{state.num_timesteps}, a write-ahead log): once the server answers again, run the same command "
                   "with resume=true; it continues this MLflow run and writes them, none lost and none twice.")


def _start(client, exp_id: str, cfg: DictConfig, resumed: RunState | None, tags: dict) -> str:
    """The MLflow run: the checkpoint's, set RUNNING again, or a new one with MLflow's context tags (user,
    source) as ``mlflow.start_run`` would give it."""
    if resumed is not None:
        client.update_run(resumed.run_id, status="RUNNING")
        return resumed.run_id
    from mlflow.tracking.context.registry import resolve_tags

    return client.create_run(exp_id, run_name=cfg.run_name, tags=resolve_tags(tags)).info.run_id


@contextmanager
def recording(cfg: DictConfig, exp_id: str, resumed: RunState | None, start_tags: dict) -> Iterator[RunRecorder]:
    """The run's recorder over its MLflow run, ended FINISHED when the body returns and FAILED when it
    raises; a server gone mid-run gives ``TrackingServerLost`` (its message says how to resume)."""
    uri, out = cfg.logger.tracking_uri, Path(cfg.paths.output_dir)
    client = import_mlflow().MlflowClient(tracking_uri=uri)
    run_id = _start(client, exp_id, cfg, resumed, start_tags)
    rec = RunRecorder(out, client, run_id, MetricBuffer(client, run_id, autocommit=cfg.budget.checkpoint_every <= 0))
    try:
        yield rec
        client.set_terminated(run_id, "FINISHED")
    except BaseException as err:
        if not (is_server(uri) and server_answers(uri) is not None):
            client.set_terminated(run_id, "FAILED")
            raise
        with short_http():
            try:
                client.set_terminated(run_id, "FAILED")
            except Exception:  # noqa: BLE001 - the server is gone; the run stays RUNNING until resumed
                pass
        if not isinstance(err, Exception):
            raise
        raise TrackingServerLost(_lost_message(cfg, out, run_id, err)) from err
