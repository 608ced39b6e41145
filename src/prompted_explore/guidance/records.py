"""Proposal records: one JSON line per proposal (prompt hash, raw answer, parsed primitive, validity
and reason, latency, tokens, cost, cache hit). Training logs the file as an MLflow artifact.

Secrets never reach the file: nothing key-like is recorded, and any configured secret value that a
backend echoed into an answer is masked before writing.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

SECRET_ENV_VARS = ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "GEMINI_API_KEY", "AZURE_API_KEY", "LLM_API_KEY")


def _secret_values() -> list[str]:
    return [v for k in SECRET_ENV_VARS if (v := os.environ.get(k)) and len(v) >= 6]


def redact(text: str, extra: tuple[str, ...] = ()) -> str:
    for s in (*_secret_values(), *extra):
        if s:
            text = text.replace(s, "***")
    return text


class ProposalLog:
    def __init__(self, path: str | Path, secrets: tuple[str, ...] = ()) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = self.path.open("a", encoding="utf-8")
        self._secrets = tuple(s for s in secrets if s)

    def write(self, record: dict) -> None:
        line = redact(json.dumps(record, default=str), self._secrets)
        self._f.write(line + "\n")
        self._f.flush()

    def close(self) -> None:
        if not self._f.closed:
            self._f.close()
