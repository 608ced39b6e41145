"""Metrics are buffered and written to MLflow in batches at commit points.

With checkpointing on, the commit point is right after a checkpoint is on disk: a run killed with
-9 loses at most the metrics of one interval, and a resumed run regenerates them, so no metric is
ever logged twice. Without checkpointing every ``log`` call commits at once (still one batch).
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

    def commit(self) -> None:
        from mlflow.entities import Metric

        with self._lock:
            pending, self._pending = self._pending, []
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

    def drop(self) -> None:
        with self._lock:
            self._pending = []


BUFFER = MetricBuffer()
