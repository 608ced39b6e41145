"""How many CPU threads one job may use when a sweep runs several jobs on one machine.

The sweep callback (``tracking.sweep``) sets ``CONCURRENT_JOBS_ENV`` for its local parallel jobs; the
embedded LLM (``guidance.embedded``) reads it. Neither imports the other: this module is below both.
"""

from __future__ import annotations

import os

CONCURRENT_JOBS_ENV = "PROMPTED_EXPLORE_CONCURRENT_JOBS"


def thread_share(n_threads: int) -> int:
    """Threads for this process's model: the configured count, capped at its share of the CPUs when
    several jobs run at once (a sweep sets CONCURRENT_JOBS_ENV). llama.cpp's threads spin at every
    barrier, so oversubscribed cores are ruinous: measured here, two embedded runs with 2 threads
    each on 2 cores made ~8 proposals/min each against ~110/min for one run alone."""
    try:
        jobs = int(os.environ.get(CONCURRENT_JOBS_ENV, "1"))
    except ValueError:
        jobs = 1
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(n_threads, cpus // max(1, jobs)))
