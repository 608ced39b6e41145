"""What a result was computed with: the package versions that decide its numbers, the CPU and the
numeric code paths in force (``cpu_pin``). Every MLflow run carries it as ``runtime.*`` tags and every
results folder's ``meta.json`` as ``environment``, so two numbers that differ can be told apart by
what they ran on, not guessed at."""

from __future__ import annotations

import json
import platform
import subprocess
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

from prompted_explore.core import cpu_pin

# the distributions whose version changes a run's numbers or how it is recorded
PACKAGES = ("torch", "stable-baselines3", "gymnasium", "pybullet", "numpy", "llama-cpp-python", "litellm", "mlflow",
            "hydra-core", "scipy")
TAG_PREFIX = "runtime."


def package_versions() -> dict[str, str]:
    out = {}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def llama_cpu_features() -> str:
    """llama.cpp's CPU features as the installed build reports them: LLAMAFILE and REPACK change the
    embedded model's rounding (guidance.embedded.model.batch_invariant), so two LLM runs that differ can be told
    apart by their build."""
    try:
        import llama_cpp
    except ImportError:
        return "not installed"
    return llama_cpp.llama_print_system_info().decode("utf-8", errors="replace").strip()


def environment() -> dict[str, str]:
    """Flat string map: python, platform, each package's version, the llama.cpp build, the CPU and its
    pinned code paths."""
    return {"python": platform.python_version(), "platform": platform.platform(),
            **{f"version.{k}": v for k, v in package_versions().items()}, "llama_cpu_features": llama_cpu_features(),
            **cpu_pin.in_force()}


def as_tags(env: dict[str, str] | None = None) -> dict[str, str]:
    return {TAG_PREFIX + k: v for k, v in (env or environment()).items()}


def git_commit(root: str | Path) -> str:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def write_meta(folder: Path, command: str, root: str | Path, **fields) -> Path:
    """A results folder's ``meta.json``: the command, the commit it ran at, the date, ``fields`` (wall
    time, seeds, results ...) and the environment it ran in. It follows the schema every results
    folder's ``meta.json`` has (tests/test_results_meta.py): ``status`` "current" and ``superseded_by``
    null unless ``fields`` say otherwise, and a ``wall_time_note`` where ``wall_time_s`` is missing or null."""
    folder.mkdir(parents=True, exist_ok=True)
    meta = {"command": command, "commit": git_commit(root), "date": datetime.now(UTC).isoformat(timespec="seconds")}
    if "wall_time_s" not in fields:
        meta["wall_time_s"] = None
    meta.update(fields)
    if meta["wall_time_s"] is None:
        meta.setdefault("wall_time_note", "not measured by the command that wrote this meta.json")
    meta.setdefault("status", "current")
    meta.setdefault("superseded_by", None)
    meta["environment"] = environment()
    path = folder / "meta.json"
    path.write_text(json.dumps(meta, indent=1) + "\n")
    return path
