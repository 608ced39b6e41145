"""A real local Ray cluster for tests: one head node listening on 127.0.0.1 only, with its own temp
dir and auth token, stopped with its whole process session by the test that started it (also when the
test fails), and checked to have left no process behind."""

from __future__ import annotations

import ipaddress
import os
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from servers import free_port, kill_session, session_alive, wait_gone

# Ray replaces --node-ip-address=127.0.0.1 by the machine's routable address and its gRPC servers then
# listen on every interface; in its single-machine mode (this variable false, the default on macOS and
# Windows) the node address stays 127.0.0.1 and GCS, raylet and agents listen on loopback only.
LOOPBACK_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0", "RAY_USAGE_STATS_ENABLED": "0"}


@dataclass(frozen=True)
class RayCluster:
    address: str  # the head's GCS address, what RAY_ADDRESS names
    env: dict[str, str]  # what a driver needs to attach: RAY_ADDRESS, the cluster's token, loopback mode
    session: int  # the process session of the head and everything it started
    temp: Path  # Ray's temp dir: session_*/logs/ holds every process's log, workers' output included


def _temp_dir(folder: Path) -> tuple[Path, bool]:
    """Ray keeps Unix sockets under <temp>/session_<date>_<pid>/sockets/, and a socket path has at most
    107 bytes: a pytest tmp_path is often too long, then a short folder in /tmp (removed afterwards)."""
    wanted = folder / "ray"
    if len(str(wanted)) <= 40:
        wanted.mkdir(parents=True, exist_ok=True)
        return wanted, False
    return Path(tempfile.mkdtemp(prefix="ray-", dir="/tmp")), True


def _address(hex_addr: str) -> ipaddress.IPv4Address | ipaddress.IPv6Address:
    """/proc/net/tcp{,6}'s local address: host-order 32-bit words in hex."""
    raw = bytes.fromhex(hex_addr)
    raw = b"".join(raw[i:i + 4][::-1] for i in range(0, len(raw), 4))
    ip = ipaddress.ip_address(raw)
    return ip.ipv4_mapped or ip if isinstance(ip, ipaddress.IPv6Address) else ip


def listening(session: int) -> dict[str, str]:
    """Every TCP socket in LISTEN state held by a process of ``session``: 'address:port' -> 'pid comm'."""
    owner = {}
    for member in session_alive(session):
        for fd in Path(f"/proc/{member.split()[0]}/fd").glob("*"):
            try:
                target = os.readlink(fd)
            except OSError:
                continue
            if target.startswith("socket:["):
                owner[target[8:-1]] = member
    found = {}
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            local, state, inode = line.split()[1], line.split()[3], line.split()[9]
            if state == "0A" and inode in owner:  # 0A: LISTEN
                host, port = local.split(":")
                found[f"{_address(host)}:{int(port, 16)}"] = owner[inode]
    return found


def assert_loopback_only(session: int) -> None:
    """Fail naming any socket of the session that listens beyond 127.0.0.1."""
    wide = {a: who for a, who in listening(session).items() if not ipaddress.ip_address(a.rsplit(":", 1)[0]).is_loopback}
    assert not wide, f"Ray listens beyond loopback: {wide}"


def stop_session(proc: subprocess.Popen, grace: float = 60.0) -> list[str]:
    """SIGTERM the head (``ray start --block`` then stops what it started, raylet first: seconds, where
    SIGTERM to every process at once leaves the GCS server draining for half a minute), SIGKILL the
    whole session for whatever is still there after ``grace`` seconds; returns what survived both."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    if not wait_gone(proc.pid, grace):
        kill_session(proc.pid, signal.SIGKILL)
        wait_gone(proc.pid, 10.0)
    proc.wait()
    return session_alive(proc.pid)


def _head_command(port: int, num_cpus: int, temp: Path) -> list[str]:
    """``ray start --head`` on loopback, every port it would otherwise take at a fixed default picked free."""
    ray = str(Path(sys.executable).with_name("ray"))
    return [ray, "start", "--head", "--block", "--node-ip-address=127.0.0.1", f"--port={port}",
            f"--num-cpus={num_cpus}", "--include-dashboard=false", "--disable-usage-stats", f"--temp-dir={temp}",
            f"--ray-client-server-port={free_port()}", f"--dashboard-port={free_port()}",
            f"--dashboard-agent-listen-port={free_port()}", "--object-store-memory=100000000"]


def _wait_started(proc: subprocess.Popen, log: Path, seconds: float = 180.0) -> None:
    """Wait (bounded) until ``ray start`` reports the runtime up; fail with its log if it exits or hangs."""
    deadline = time.monotonic() + seconds
    while "Ray runtime started" not in log.read_text():
        if proc.poll() is not None:
            raise RuntimeError(f"ray start exited ({proc.returncode}): {log.read_text()[-3000:]}")
        if time.monotonic() > deadline:
            raise RuntimeError(f"ray start did not finish within {seconds:.0f} s: {log.read_text()[-3000:]}")
        time.sleep(0.5)


def user_shell_env(folder: Path) -> dict[str, str]:
    """The environment of a shell a user starts the cluster from: none of the CPU pin's variables (the test process
    has them: importing prompted_explore applied the pin), and, as in a worker that imported numpy before the job's
    code ran (issue 45), numpy imported at every Python start of the cluster (a sitecustomize on PYTHONPATH), each
    Ray worker noting in ``site/workers/<pid>`` the pin's numpy variable as numpy saw it (``numpy_saw_the_pin``)."""
    from prompted_explore.core.cpu_pin import PIN_SWITCH, VARIABLES

    site = folder / "site"
    (site / "workers").mkdir(parents=True, exist_ok=True)
    # every Ray worker notes what numpy saw at its import (the pin's variable or nothing): machine-independent
    # evidence of whether the pin reached the worker before numpy did (on an AVX-512 CPU the job also refuses)
    (site / "sitecustomize.py").write_text(
        "import os, sys\n"
        "import numpy  # noqa: F401  (a worker that has numpy before the job)\n"
        "if any('default_worker' in a for a in sys.argv):\n"
        f"    open(os.path.join({str(site / 'workers')!r}, str(os.getpid())), 'w').write("
        "os.environ.get('NPY_DISABLE_CPU_FEATURES', ''))\n")
    env = {k: v for k, v in os.environ.items() if k not in VARIABLES and k != PIN_SWITCH}
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(site), env.get("PYTHONPATH", "")) if p)
    return env


def numpy_saw_the_pin(folder: Path) -> list[str]:
    """What numpy saw of the pin in each Ray worker of the cluster started in ``folder`` (one entry a worker)."""
    return [p.read_text() for p in sorted((Path(folder) / "site" / "workers").glob("*"))]


@contextmanager
def ray_cluster(folder: Path, num_cpus: int = 2) -> Iterator[RayCluster]:
    """A one-node Ray cluster (token authentication, as Ray's default asks) in its own process session, started
    from a user's shell environment (``user_shell_env``: no CPU pin, numpy imported before any job), checked to
    listen on loopback only (after start and again at the end); on exit the session is stopped and asserted empty,
    also when the test failed."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    temp, made = _temp_dir(folder)
    port, token = free_port(), secrets.token_hex(32)
    # the autoscaler's and the dashboard's metrics ports are fixed (44217, 44227) unless set: two clusters
    # on one machine (another test run's) would collide
    env = {**LOOPBACK_ENV, "RAY_AUTH_TOKEN": token, "AUTOSCALER_METRIC_PORT": str(free_port()),
           "DASHBOARD_METRIC_PORT": str(free_port())}
    log = folder / "ray-start.log"
    with log.open("w") as out:
        proc = subprocess.Popen(_head_command(port, num_cpus, temp), stdout=out, stderr=subprocess.STDOUT,
                                env={**user_shell_env(folder), **env}, start_new_session=True)
    try:
        _wait_started(proc, log)
        assert_loopback_only(proc.pid)
        assert f"127.0.0.1:{port}" in listening(proc.pid)  # the GCS, where drivers attach
        yield RayCluster(f"127.0.0.1:{port}", {**env, "RAY_ADDRESS": f"127.0.0.1:{port}"}, proc.pid, temp)
        assert_loopback_only(proc.pid)  # workers and agents started meanwhile too
    finally:
        left = stop_session(proc)
        if made:
            shutil.rmtree(temp, ignore_errors=True)
        assert not left, f"Ray processes left after stopping the cluster: {left}"
