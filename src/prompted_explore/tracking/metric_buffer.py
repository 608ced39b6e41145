"""Metrics are buffered and written to MLflow in batches at commit points.

With checkpointing on, the commit point is a checkpoint: the interval's metrics are written into the
checkpoint first (a write-ahead log), then to MLflow. A run killed with -9 before the checkpoint is on
disk regenerates the interval when it resumes; one killed after it finds the interval in the
checkpoint and writes what MLflow does not have yet (``write_missing``). So no metric is lost and none
is logged twice. Without checkpointing every ``log`` call commits at once (still one batch).

The same log covers a tracking server that stops answering mid-run (docs/dashboard.md): the write
after a checkpoint is the first MLflow call to fail, and the run ends there (run.recorder raises
``TrackingServerLost``) instead of training on while metrics pile up in memory. So only the
last checkpoint's interval can be missing from MLflow, and ``resume=true`` (once the server answers)
writes exactly those (``write_missing``); a run never writes checkpoint N+1 after failing to write
checkpoint N's metrics. Without checkpointing there is nothing to resume: the run must be redone.

A buffer belongs to one run (``run.recorder.RunRecorder`` owns it) and writes through an explicit
client and run id: no module-global state, no reliance on MLflow's active run.
"""

from __future__ import annotations

import threading
import time

Triple = tuple[str, float, int]  # (key, value, step)


class MetricBuffer:
    """The metrics of one MLflow run (``client``, ``run_id``) not yet committed."""

    def __init__(self, client, run_id: str, autocommit: bool) -> None:
        self.client, self.run_id, self.autocommit = client, run_id, autocommit
        self._pending: list[Triple] = []
        self._lock = threading.Lock()

    def log(self, metrics: dict, step: int) -> None:
        with self._lock:
            self._pending += [(k, float(v), int(step)) for k, v in metrics.items()]
        if self.autocommit:
            self.commit()

    def take(self) -> list[Triple]:
        """The metrics logged since the last take/commit, removed from the buffer."""
        with self._lock:
            pending, self._pending = self._pending, []
        return pending

    def commit(self) -> None:
        self.write(self.take())

    def write(self, pending: list[Triple]) -> None:
        """Write (key, value, step) triples to the run in batches."""
        from mlflow.entities import Metric

        if not pending:
            return
        now = int(time.time() * 1000)
        batch = [Metric(k, float(v), now, int(s)) for k, v, s in pending]
        for i in range(0, len(batch), 1000):  # MLflow's batch limit
            self.client.log_batch(self.run_id, metrics=batch[i : i + 1000])

    def write_missing(self, pending: list[Triple]) -> int:
        """Write those of ``pending`` whose (key, step) the run does not have; returns how many.

        Used on resume with the metrics a checkpoint carries: the kill may have come before, during
        or after their MLflow write.
        """
        if not pending:
            return 0
        keys = {k for k, _, _ in pending}
        logged = {k: {m.step for m in self.client.get_metric_history(self.run_id, k)} for k in keys}
        missing = [(k, float(v), int(s)) for k, v, s in pending if int(s) not in logged[k]]
        self.write(missing)
        return len(missing)
