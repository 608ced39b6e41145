"""How many CPU threads one job may use when a sweep runs several jobs on one machine.

The sweep callback (``tracking.sweep``) sets ``CONCURRENT_JOBS_ENV`` for its local parallel jobs; the
embedded LLM (``guidance.embedded``) reads it. Neither imports the other: this module is below both.
"""

from __future__ import annotations

import os

CONCURRENT_JOBS_ENV = "PROMPTED_EXPLORE_CONCURRENT_JOBS"


def thread_share(n_threads: int | str) -> int:
    """Threads for this process's model: its share of the CPUs (the CPUs it may run on, divided by the jobs a
    sweep runs at once, CONCURRENT_JOBS_ENV) for ``auto``, or the configured count capped at that share.
    llama.cpp's threads spin at every barrier, so oversubscribed cores are ruinous: measured here, two embedded
    runs with 2 threads each on 2 cores made ~8 proposals/min each against ~110/min for one run alone."""
    try:
        jobs = int(os.environ.get(CONCURRENT_JOBS_ENV, "1"))
    except ValueError:
        jobs = 1
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    share = max(1, cpus // max(1, jobs))
    if n_threads == "auto":
        return share
    if isinstance(n_threads, bool) or not isinstance(n_threads, int) or n_threads < 1:
        raise ValueError(f"proposer.embedded.n_threads must be auto or a count >= 1, got {n_threads!r}")
    return min(n_threads, share)
