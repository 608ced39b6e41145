"""Hydra callback for multiruns: one parent MLflow run per sweep, every job a child of it.

The store and the experiment are created here, in the launching process, before any worker starts
(SQLite breaks on concurrent first use). The parent run id reaches each job twice over: through the
environment of the launching process, which joblib/loky workers and submitit's processes inherit, and
through this callback itself, which Hydra pickles into every job with its context and calls there
(``on_job_start``). The second is the one that counts on Ray: a worker of an existing cluster is a
child of that cluster's raylet, not of the launching process, and never sees its environment.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

PARENT_ENV = "PROMPTED_EXPLORE_PARENT_RUN_ID"
FAILED_DIR = "failed_jobs"  # in the sweep folder: one file per failed job (its name and its error's first line)
FAILED_TAG = "failed_job."  # on the parent run: the same, for jobs on machines that do not share the folder


class SweepFailed(SystemExit):
    """Some jobs of a multirun failed: raised after every job has ended, so the command exits 1 printing which.
    A SystemExit, not an Exception: Hydra turns a callback's exceptions into warnings and exits 0."""


def report_failed_job(config: DictConfig, error: BaseException) -> None:
    """Called by a job that failed (train.main): leaves its name and its error's first line where the launching
    process looks at the sweep's end — a file in the sweep folder and a tag on the parent run (best effort each:
    the reason the job failed may be that the store does not answer)."""
    from hydra.core.hydra_config import HydraConfig

    hydra = HydraConfig.get()
    name = hydra.job.override_dirname or hydra.job.name
    first = (str(error).strip().splitlines() or [type(error).__name__])[0]
    line = f"{name}: {type(error).__name__}: {first}"[:480]
    try:
        folder = Path(hydra.sweep.dir) / FAILED_DIR
        folder.mkdir(parents=True, exist_ok=True)
        (folder / f"{hydra.job.num}.txt").write_text(line + "\n")
    except OSError:
        pass
    parent = os.environ.get(PARENT_ENV)
    if parent:
        try:
            from prompted_explore.tracking.mlflow_store import import_mlflow

            client = import_mlflow().tracking.MlflowClient(tracking_uri=_tracking_uri(config))
            client.set_tag(parent, f"{FAILED_TAG}{hydra.job.num}", line)
        except Exception:  # noqa: BLE001 - the file and the job's log say it already
            pass


def failed_jobs(sweep_dir: str | Path, parent_tags: dict[str, str]) -> list[str]:
    """Each failed job once, in job order: from the sweep folder's files and the parent run's tags."""
    found = {k.removeprefix(FAILED_TAG): v for k, v in parent_tags.items() if k.startswith(FAILED_TAG)}
    folder = Path(sweep_dir) / FAILED_DIR
    if folder.is_dir():
        found.update({p.stem: p.read_text().strip() for p in folder.glob("*.txt")})
    return [found[k] for k in sorted(found, key=lambda k: (len(k), k))]


def _tracking_uri(config: DictConfig) -> str:
    """The sweep's store. The default URI lives under ``${hydra:runtime.cwd}``, which only resolves
    once Hydra's config is registered: jobs have it, the launching process does not yet."""
    from hydra.core.hydra_config import HydraConfig
    from omegaconf import OmegaConf

    if not HydraConfig.initialized():
        HydraConfig.instance().set_config(config)
    return OmegaConf.select(config, "logger.tracking_uri")


class MLflowSweepCallback(Callback):
    def __init__(self) -> None:
        self.parent_id: str | None = None

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        from omegaconf import OmegaConf

        from prompted_explore.tracking.mlflow_store import import_mlflow, prepare_store

        mlflow = import_mlflow()
        uri = _tracking_uri(config)
        exp_id = prepare_store(uri, config.logger.experiment)
        client = mlflow.tracking.MlflowClient(tracking_uri=uri)
        sweep = OmegaConf.select(config, "hydra.sweeper.params") or {}
        task = [str(o) for o in (OmegaConf.select(config, "hydra.overrides.task") or [])]
        swept = [o.split("=", 1)[1] for o in task if o.startswith("experiment=")]
        run = client.create_run(exp_id, run_name=f"sweep__{swept[0] if swept else config.method}", tags={
            "sweep": "true", "sweep_params": str(dict(sweep))})
        self.parent_id = run.info.run_id
        os.environ[PARENT_ENV] = self.parent_id
        # (the jobs' CPU shares need nothing from here: each running job notes itself, core/cpu_share.busy_job)

    def on_job_start(self, config: DictConfig, **kwargs: Any) -> None:
        """In the job's process, wherever it runs: the parent id this callback got at the sweep's start
        (also replacing a stale one left in a reused worker by an earlier sweep)."""
        if self.parent_id is not None:
            os.environ[PARENT_ENV] = self.parent_id

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        if self.parent_id is None:
            return

        from prompted_explore.tracking.mlflow_store import import_mlflow, is_server, masked_uri, server_answers

        uri = _tracking_uri(config)
        failed: list[str] = []
        if is_server(uri) and server_answers(uri) is not None:  # gone mid-sweep: its jobs said so and how to resume
            logging.getLogger(__name__).error("tracking server %s does not answer: sweep run %s stays RUNNING",
                                              masked_uri(uri), self.parent_id)
            failed = failed_jobs(config.hydra.sweep.dir, {})
        else:
            client = import_mlflow().tracking.MlflowClient(tracking_uri=uri)
            failed = failed_jobs(config.hydra.sweep.dir, client.get_run(self.parent_id).data.tags)
            client.set_terminated(self.parent_id, status="FAILED" if failed else "FINISHED")
        os.environ.pop(PARENT_ENV, None)
        if failed:
            raise SweepFailed(f"{len(failed)} job(s) of the sweep failed (the others ran to their end):\n  "
                              + "\n  ".join(failed))
