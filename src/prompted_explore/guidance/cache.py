"""Persistent proposal cache (SQLite), keyed on (model, prompt, sampling parameters).

litellm 1.111 dropped its disk cache, so reruns keep their own: an identical request returns the
stored answer without a call (and at no cost). Hits and misses are counted.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import threading
import time
from pathlib import Path


def cache_key(model: str, messages: list[dict], sampling: dict) -> str:
    blob = json.dumps({"model": model, "messages": messages, "sampling": sampling}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


def _enable_wal(db: sqlite3.Connection, attempts: int = 200, pause_s: float = 0.05) -> None:
    """Switch the file to WAL (parallel sweep jobs share one cache). The switch needs an exclusive lock,
    and a second process opening the same fresh file at that moment gets "database is locked" at once —
    SQLite does not always call the busy handler for it — so retry for up to ~10 s before giving up."""
    for attempt in range(attempts):
        try:
            db.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as err:
            if "locked" not in str(err) or attempt == attempts - 1:
                raise
            time.sleep(pause_s)


class ProposalCache:
    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.path, check_same_thread=False, timeout=30)
        _enable_wal(self._db)
        self._db.execute(
            "CREATE TABLE IF NOT EXISTS proposals (key TEXT PRIMARY KEY, model TEXT, text TEXT, "
            "tokens_in INTEGER, tokens_out INTEGER, cost REAL, created REAL)"
        )
        self._db.commit()
        self.hits = 0
        self.misses = 0

    def get(self, key: str) -> dict | None:
        with self._lock:
            row = self._db.execute("SELECT text, tokens_in, tokens_out, cost FROM proposals WHERE key = ?", (key,)).fetchone()
        if row is None:
            self.misses += 1
            return None
        self.hits += 1
        return {"text": row[0], "tokens_in": row[1], "tokens_out": row[2], "cost": row[3]}

    def put(self, key: str, model: str, text: str, tokens_in: int, tokens_out: int, cost: float) -> None:
        with self._lock:
            self._db.execute(
                "INSERT OR REPLACE INTO proposals VALUES (?, ?, ?, ?, ?, ?, ?)",
                (key, model, text, tokens_in, tokens_out, cost, time.time()),
            )
            self._db.commit()

    def close(self) -> None:
        with self._lock:
            self._db.close()
