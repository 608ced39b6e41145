"""Real servers for tests, on 127.0.0.1 only, stopped by the test that started them (also when it fails).

The process handling (own session, stopped through its process group: `mlflow server`'s uvicorn
children outlive a SIGTERM to the CLI alone) lives in prompted_explore.tracking.server, shared with
experiments/dashboard_screenshot.py.
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from prompted_explore.tracking.server import MlflowServer, free_port, stop_group, wait_for

__all__ = ["MlflowServer", "free_port", "mlflow_server", "restartable_mlflow_server", "stop", "wait_for"]
stop = stop_group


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
        session = server.proc.pid if server.proc is not None else None
        server.stop()
        if session is not None:  # the server's whole session is gone (mlflow server spawns helpers)
            assert wait_gone(session, 10.0), f"processes left after stopping the server: {session_alive(session)}"


@contextmanager
def mlflow_server(folder: Path, port: int | None = None) -> Iterator[str]:
    """``mlflow server`` with a SQLite backend and a local artifact root under ``folder``, serving
    artifacts over HTTP (the multi-machine setup); yields its tracking URI."""
    with restartable_mlflow_server(folder, port) as server:
        yield server.uri
