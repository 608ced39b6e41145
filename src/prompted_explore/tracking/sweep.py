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
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from prompted_explore.core.cpu_share import CONCURRENT_JOBS_ENV

PARENT_ENV = "PROMPTED_EXPLORE_PARENT_RUN_ID"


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
        n_jobs = OmegaConf.select(config, "hydra.launcher.n_jobs")
        if isinstance(n_jobs, int) and n_jobs > 1:  # local parallel jobs share the CPUs (embedded LLM threads)
            os.environ[CONCURRENT_JOBS_ENV] = str(n_jobs)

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
        if is_server(uri) and server_answers(uri) is not None:  # gone mid-sweep: its jobs said so and how to resume
            logging.getLogger(__name__).error("tracking server %s does not answer: sweep run %s stays RUNNING",
                                              masked_uri(uri), self.parent_id)
        else:
            import_mlflow().tracking.MlflowClient(tracking_uri=uri).set_terminated(self.parent_id)
        os.environ.pop(PARENT_ENV, None)
        os.environ.pop(CONCURRENT_JOBS_ENV, None)
