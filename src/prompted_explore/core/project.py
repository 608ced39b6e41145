"""Where the project's own files are: the repository root of this (editable) install and its conf/ tree.

Derived once, here: modules that read shipped configs (prompts, proposer files) or write beside the project
(the default MLflow store, the results) import it instead of counting ``parents[...]`` themselves."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]  # src/prompted_explore/core/project.py -> the repository root
CONF = ROOT / "conf"
