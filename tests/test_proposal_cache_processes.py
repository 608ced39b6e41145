"""Two real processes write one proposal cache at once (a sweep's jobs share paths.proposal_cache):
no entry is lost, shared keys hold one of the written answers, and the file stays intact."""

import sqlite3
import subprocess
import sys

WRITER = r"""
import sys
from prompted_explore.guidance.cache import ProposalCache
path, who, n, shared = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
cache = ProposalCache(path)
for i in range(n):
    cache.put(f"{who}-{i}", "m", f"answer {who} {i}", 10, 5, 0.0)
    if i < shared:
        cache.put(f"shared-{i}", "m", f"shared answer {i}", 10, 5, 0.0)
    if i % 7 == 0:
        cache.get(f"shared-{i // 2}")
cache.close()
"""


def test_two_processes_writing_one_cache_lose_nothing(tmp_path):
    path, n, shared = tmp_path / "proposal_cache.sqlite", 400, 100
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(path), who, str(n), str(shared)],
                              stderr=subprocess.PIPE, text=True) for who in ("a", "b")]
    for p in procs:
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err[-2000:]
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    keys = {k for (k,) in db.execute("SELECT key FROM proposals")}
    assert keys == {f"{w}-{i}" for w in "ab" for i in range(n)} | {f"shared-{i}" for i in range(shared)}
    assert db.execute("SELECT COUNT(*) FROM proposals WHERE key LIKE 'shared-%' AND text LIKE 'shared answer %'"
                      ).fetchone() == (shared,)
    db.close()
