"""Real servers for tests, on 127.0.0.1 only, stopped by the test that started them (also when it fails).

The process handling (own session, stopped through its process group: `mlflow server`'s uvicorn
children outlive a SIGTERM to the CLI alone) lives in prompted_explore.tracking.server, shared with
experiments/dashboard_screenshot.py.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from prompted_explore.tracking.server import MlflowServer, free_port, stop_group, wait_for

__all__ = ["MlflowServer", "free_port", "mlflow_server", "restartable_mlflow_server", "stop", "wait_for"]
stop = stop_group


@contextmanager
def restartable_mlflow_server(folder: Path, port: int | None = None) -> Iterator[MlflowServer]:
    """``mlflow server`` with a SQLite backend (``folder/server.db``) and a local artifact root
    (``folder/artifacts``) served over HTTP (the multi-machine setup), on a fixed port: the test may
    ``crash`` it and ``start`` it again on the same port and database; stopped at the end whatever
    state the test left it in."""
    folder = Path(folder)
    server = MlflowServer(f"sqlite:///{folder}/server.db", folder / "mlflow-server.log", folder / "artifacts", port)
    try:
        server.start()
        yield server
    finally:
        server.stop()


@contextmanager
def mlflow_server(folder: Path, port: int | None = None) -> Iterator[str]:
    """``mlflow server`` with a SQLite backend and a local artifact root under ``folder``, serving
    artifacts over HTTP (the multi-machine setup); yields its tracking URI."""
    with restartable_mlflow_server(folder, port) as server:
        yield server.uri
