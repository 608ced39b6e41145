"""Metrics are buffered and written to MLflow in batches at commit points.

With checkpointing on, the commit point is a checkpoint: the interval's metrics are written into the
checkpoint first (a write-ahead log), then to MLflow. A run killed with -9 before the checkpoint is on
disk regenerates the interval when it resumes; one killed after it finds the interval in the
checkpoint and writes what MLflow does not have yet (``write_missing``). So no metric is lost and none
is logged twice. Without checkpointing every ``log`` call commits at once (still one batch).

The same log covers a tracking server that stops answering mid-run (docs/dashboard.md): the write
after a checkpoint is the first MLflow call to fail, and the run ends there (run.context.open_run
raises ``TrackingServerLost``) instead of training on while metrics pile up in memory. So only the
last checkpoint's interval can be missing from MLflow, and ``resume=true`` (once the server answers)
writes exactly those (``write_missing``); a run never writes checkpoint N+1 after failing to write
checkpoint N's metrics. Without checkpointing there is nothing to resume: the run must be redone.
"""

from __future__ import annotations

import threading

from prompted_explore.tracking.mlflow_store import import_mlflow


class MetricBuffer:
    def __init__(self, autocommit: bool = True) -> None:
        self.autocommit = autocommit
        self._pending: list[tuple[str, float, int]] = []
        self._lock = threading.Lock()

    def log(self, metrics: dict, step: int) -> None:
        with self._lock:
            self._pending += [(k, float(v), int(step)) for k, v in metrics.items()]
        if self.autocommit:
            self.commit()

    def take(self) -> list[tuple[str, float, int]]:
        """The metrics logged since the last take/commit, removed from the buffer."""
        with self._lock:
            pending, self._pending = self._pending, []
        return pending

    def commit(self) -> None:
        self.write(self.take())

    def write(self, pending: list[tuple[str, float, int]]) -> None:
        """Write (key, value, step) triples to the active MLflow run in batches."""
        from mlflow.entities import Metric

        if not pending:
            return
        mlflow = import_mlflow()
        run = mlflow.active_run()
        if run is None:
            return
        import time

        now = int(time.time() * 1000)
        batch = [Metric(k, v, now, s) for k, v, s in pending]
        client = mlflow.tracking.MlflowClient()
        for i in range(0, len(batch), 1000):  # MLflow's batch limit
            client.log_batch(run.info.run_id, metrics=batch[i : i + 1000])

    def write_missing(self, pending: list[tuple[str, float, int]]) -> int:
        """Write those of ``pending`` whose (key, step) the active run does not have; returns how many.

        Used on resume with the metrics a checkpoint carries: the kill may have come before, during
        or after their MLflow write.
        """
        mlflow = import_mlflow()
        run = mlflow.active_run()
        if run is None or not pending:
            return 0
        client = mlflow.tracking.MlflowClient()
        logged = {k: {m.step for m in client.get_metric_history(run.info.run_id, k)} for k in {k for k, _, _ in pending}}
        missing = [(k, float(v), int(s)) for k, v, s in pending if int(s) not in logged[k]]
        self.write(missing)
        return len(missing)

    def drop(self) -> None:
        with self._lock:
            self._pending = []


BUFFER = MetricBuffer()
