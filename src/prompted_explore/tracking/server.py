"""An ``mlflow server`` (or ``mlflow ui``) process on 127.0.0.1, started and stopped as one process group.

Used by the tests (tests/servers.py) and by ``experiments/dashboard_screenshot.py``; ``make mlflow-server``
runs the same command in the foreground. ``mlflow server`` starts uvicorn (and its workers) as
children that outlive a SIGTERM sent to the CLI alone, so the server gets its own session and is
stopped through its process group.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

# `mlflow server` over a SQL store also starts eight huey consumers for MLflow's GenAI jobs (judges,
# trace rollups) that this project never uses: on two cores they only slow everything down.
SERVER_ENV = {"MLFLOW_SERVER_ENABLE_JOB_EXECUTION": "false", "MLFLOW_DISABLE_TELEMETRY": "true", "DO_NOT_TRACK": "true"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(url: str, proc: subprocess.Popen, log: Path, seconds: float = 90.0) -> None:
    """Poll ``url`` until it answers; fail with the server's log if it exits or stays silent."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited ({proc.returncode}): {log.read_text()[-3000:]}")
        try:
            urllib.request.urlopen(url, timeout=2)
            return
        except OSError:
            time.sleep(0.5)
    raise RuntimeError(f"server did not answer {url} within {seconds:.0f} s: {log.read_text()[-3000:]}")


def stop_group(proc: subprocess.Popen, sig: int = signal.SIGTERM) -> None:
    """Stop the process group led by ``proc``: ``sig`` (SIGTERM: a clean shutdown, up to 15 s), then
    SIGKILL for whatever of the group is left."""
    try:
        os.killpg(proc.pid, sig)
        proc.wait(timeout=15)
    except (ProcessLookupError, subprocess.TimeoutExpired):
        pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


class MlflowServer:
    """``mlflow <command>`` over ``backend`` (a SQLite URI) on 127.0.0.1:``port``. With ``artifacts``
    (a folder) the server stores and serves the artifacts of the experiments it creates
    (``mlflow-artifacts:/``), so clients on other machines upload them over HTTP. ``stop`` then
    ``start`` restarts it on the same port and backend; ``crash`` SIGKILLs it at once."""

    def __init__(self, backend: str, log: Path, artifacts: Path | None = None, port: int | None = None,
                 command: str = "server") -> None:
        self.backend, self.log, self.artifacts, self.command = backend, Path(log), artifacts, command
        self.port = port or free_port()
        self.uri = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None

    def start(self) -> str:
        cmd = [sys.executable, "-m", "mlflow", self.command, "--backend-store-uri", self.backend,
               "--host", "127.0.0.1", "--port", str(self.port), "--workers", "1"]
        if self.artifacts is not None:
            cmd += ["--artifacts-destination", str(self.artifacts)]
        self.log.parent.mkdir(parents=True, exist_ok=True)
        with self.log.open("a") as out:
            self.proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
                                         env={**os.environ, **SERVER_ENV})
        try:
            wait_for(self.uri + "/health", self.proc, self.log)
        except BaseException:
            self.stop()
            raise
        return self.uri

    def stop(self) -> None:
        if self.proc is not None:
            stop_group(self.proc)
            self.proc = None

    def crash(self) -> None:
        """SIGKILL the whole server at once, as a machine or network failure drops it."""
        if self.proc is not None:
            stop_group(self.proc, signal.SIGKILL)
            self.proc = None

    def __enter__(self) -> MlflowServer:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
