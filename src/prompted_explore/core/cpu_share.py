"""How many CPU threads this process's embedded model may use: the cores the machine's other jobs leave it.

Every training run notes itself, for as long as it runs, in a per-user folder of the machine's temp dir
(``busy_job``; a note is its process id and start time, so a crashed run's note is recognised and removed). The
embedded model asks ``thread_share`` before each call: the CPUs this process may run on, divided by the live jobs
(this process counted once). So a sweep's LLM job takes the core its other job leaves from its next call on, a lone
``train`` takes every core, and two runs started by hand take one core each instead of spinning on each other's.
The thread count changes no answer (tests/test_lookup_decoding.py), only its speed.

``CONCURRENT_JOBS_ENV`` fixes the job count instead (a user keeping cores for other work, or a benchmark holding
the model to one thread). Nothing here imports the layers that use it (the embedded model, the run context).
"""

from __future__ import annotations

import atexit
import logging
import os
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

CONCURRENT_JOBS_ENV = "PROMPTED_EXPLORE_CONCURRENT_JOBS"  # a fixed count of jobs sharing the CPUs (unset: the live notes)
JOBS_DIR_ENV = "PROMPTED_EXPLORE_JOBS_DIR"  # where the notes live (unset: <tempdir>/prompted-explore-jobs-<uid>)
log = logging.getLogger(__name__)
_held = {"depth": 0, "note": None, "pid": None}
_lock = threading.Lock()


def jobs_dir() -> Path:
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    return Path(os.environ.get(JOBS_DIR_ENV) or Path(tempfile.gettempdir()) / f"prompted-explore-jobs-{uid}")


def _start_time(pid: int) -> str | None:
    """The process's start time (clock ticks since boot, /proc), or None where it does not run (or no /proc)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[19]  # field 22; the name before ")" may hold spaces


def _alive(pid: int, started: str) -> bool:
    if Path("/proc/self/stat").exists():
        return _start_time(pid) == started
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def live_jobs() -> set[int]:
    """Process ids of the jobs running now (the notes of ended processes are removed on the way)."""
    folder = jobs_dir()
    try:
        names = os.listdir(folder)
    except OSError:
        return set()
    live = set()
    for name in names:
        pid_s, _, started = name.partition("-")
        if not pid_s.isdigit():
            continue
        if _alive(int(pid_s), started):
            live.add(int(pid_s))
        else:
            (folder / name).unlink(missing_ok=True)
    return live


def _release() -> None:
    note, _held["note"] = _held["note"], None
    if note is not None and _held["pid"] == os.getpid():  # a forked child never removes its parent's note
        note.unlink(missing_ok=True)


atexit.register(_release)


@contextmanager
def busy_job() -> Iterator[None]:
    """Note this process as a job using a core while the block runs (nested blocks keep one note)."""
    with _lock:
        _held["depth"] += 1
        if _held["note"] is None:
            folder = jobs_dir()
            pid = os.getpid()
            note = folder / f"{pid}-{_start_time(pid) or ''}"
            try:
                folder.mkdir(parents=True, exist_ok=True)
                note.touch()
            except OSError as err:  # a read-only or odd temp dir: the run goes on, unseen by other jobs' shares
                log.warning("cannot note this job in %s (%s): other jobs' embedded models will not count it", folder, err)
            else:
                _held["note"], _held["pid"] = note, pid
    try:
        yield
    finally:
        with _lock:
            _held["depth"] -= 1
            if _held["depth"] == 0:
                _release()


def concurrent_jobs() -> int:
    """The jobs sharing this machine's CPUs now: CONCURRENT_JOBS_ENV where set, else the live notes with this
    process counted once whether it holds a note or not."""
    fixed = os.environ.get(CONCURRENT_JOBS_ENV)
    if fixed:
        try:
            return max(1, int(fixed))
        except ValueError:
            pass
    return len(live_jobs() | {os.getpid()})


def thread_share(n_threads: int | str) -> int:
    """Threads for this process's model now: its share of the CPUs (the CPUs it may run on divided by
    ``concurrent_jobs``) for ``auto``, or the configured count capped at that share. llama.cpp's threads spin at
    every barrier, so oversubscribed cores are ruinous: measured here, two embedded runs with 2 threads each on
    2 cores made ~8 proposals/min each against ~110/min for one run alone."""
    if n_threads != "auto" and (isinstance(n_threads, bool) or not isinstance(n_threads, int) or n_threads < 1):
        raise ValueError(f"proposer.embedded.n_threads must be auto or a count >= 1, got {n_threads!r}")
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    share = max(1, cpus // concurrent_jobs())
    return share if n_threads == "auto" else min(n_threads, share)
