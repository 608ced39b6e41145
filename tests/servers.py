"""Real servers for tests, on 127.0.0.1 only, stopped by the test that started them (also when it fails)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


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


def session_alive(session: int) -> list[str]:
    """The live (non-zombie) processes of a process session, as 'pid comm': what a server started with
    ``start_new_session=True`` and everything it spawned, wherever they were reparented."""
    alive = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:  # ended meanwhile
            continue
        comm, rest = text[text.index("(") + 1:text.rindex(")")], text[text.rindex(")") + 2:].split()
        if rest[0] != "Z" and int(rest[3]) == session:
            alive.append(f"{stat.parent.name} {comm}")
    return alive


def wait_gone(session: int, seconds: float) -> bool:
    """Wait (bounded) until no process of ``session`` is left; whether none is."""
    deadline = time.monotonic() + seconds
    while session_alive(session) and time.monotonic() < deadline:
        time.sleep(0.2)
    return not session_alive(session)


def kill_session(session: int, sig: int) -> None:
    """Signal the session's process group, and any member that left it."""
    try:
        os.killpg(session, sig)
    except ProcessLookupError:
        pass
    for member in session_alive(session):
        try:
            os.kill(int(member.split()[0]), sig)
        except ProcessLookupError:
            pass


def stop(proc: subprocess.Popen) -> None:
    """Stop a server started in a session of its own with everything it spawned (``mlflow server``
    leaves its job consumers running when only its own process is terminated); fail if any survives."""
    kill_session(proc.pid, signal.SIGTERM)
    if not wait_gone(proc.pid, 15.0):
        kill_session(proc.pid, signal.SIGKILL)
        wait_gone(proc.pid, 10.0)
    proc.wait()
    left = session_alive(proc.pid)
    assert not left, f"processes left after stopping the server: {left}"


@contextmanager
def mlflow_server(folder: Path, port: int | None = None) -> Iterator[str]:
    """``mlflow server`` with a SQLite backend and a local artifact root under ``folder``, serving
    artifacts over HTTP (the multi-machine setup); yields its tracking URI."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    port = port or free_port()
    log = folder / "mlflow-server.log"
    cmd = [sys.executable, "-m", "mlflow", "server", "--backend-store-uri", f"sqlite:///{folder}/server.db",
           "--artifacts-destination", str(folder / "artifacts"), "--host", "127.0.0.1", "--port", str(port),
           "--workers", "1"]
    # the server's job runner (GenAI scheduled jobs) would start 8 consumer processes of its own: the tests
    # need none of them, and each costs seconds of CPU to start
    env = {**os.environ, "MLFLOW_SERVER_ENABLE_JOB_EXECUTION": "false"}
    with log.open("w") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True, env=env)
    try:
        uri = f"http://127.0.0.1:{port}"
        wait_for(uri + "/health", proc, log)
        yield uri
    finally:
        stop(proc)
