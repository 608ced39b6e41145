"""Which stored runs a reproduction counts: an embedded-LLM run belongs to the llama.cpp build that answered it.

The embedded model's answers are a function of the prompt *and* of the kernels that compute its logits: the
batch-invariant build of 2026-12-17 (docs/reproducibility.md) rounds differently from the earlier one, and a
near-tie flips an answer, hence a run. The config hash names the config, not the install (as with the CPU pin),
so a store that holds LLM runs of another build would count them as done and Table I would mix builds. Every run
tags the build it ran on (``runtime.llama_cpu_features``, ``runtime.version.llama-cpp-python``); a run that asked
the embedded model counts for a reproduction only when both match this process's install — runs without the
feature tag predate it and are on the earlier build. Runs that never asked it (no guidance, the heuristic or random
guide, an API model) count whatever the build. ``any`` counts every run: for reading a store made on purpose with
another install (the confirmation's frozen one).
"""

from __future__ import annotations

import pandas as pd

from prompted_explore.core.run_environment import llama_cpu_features, package_versions

FEATURES_TAG = "tags.runtime.llama_cpu_features"
VERSION_TAG = "tags.runtime.version.llama-cpp-python"
CHOICES = ("current", "any")


def _column(runs: pd.DataFrame, name: str) -> pd.Series:
    return runs[name] if name in runs else pd.Series([None] * len(runs), index=runs.index, dtype=object)


def asked_embedded_llm(runs: pd.DataFrame) -> pd.Series:
    """Runs whose guidance asked the in-process model: an LLM proposer on an ``embedded/`` model and a window > 0
    (``guidance=off`` reads "False" in MLflow: YAML's ``off``; ``analysis.table.at_default_window``)."""
    model = _column(runs, "params.proposer.model").fillna("").astype(str)
    window = pd.to_numeric(_column(runs, "params.guidance.t_guide"), errors="coerce").fillna(0)
    guided = ~_column(runs, "params.guidance.name").astype(str).isin(["off", "False"]) & window.gt(0)
    return _column(runs, "params.proposer.kind").eq("llm") & model.str.startswith("embedded/") & guided


def this_build() -> dict[str, str]:
    """This process's llama.cpp build, as a run tags it."""
    return {FEATURES_TAG: llama_cpu_features(), VERSION_TAG: package_versions()["llama-cpp-python"]}


def counted_runs(runs: pd.DataFrame, llm_build: str, build: dict[str, str] | None = None) -> tuple[pd.DataFrame, int]:
    """The runs a reproduction counts, and how many embedded-LLM runs of another build it left out."""
    if llm_build not in CHOICES:
        raise ValueError(f"llm_build={llm_build!r}: one of {CHOICES}")
    if llm_build == "any" or runs.empty:
        return runs, 0
    build = build or this_build()
    same = pd.Series(True, index=runs.index)
    for tag, value in build.items():
        same &= _column(runs, tag).eq(value)
    other = asked_embedded_llm(runs) & ~same
    return runs[~other], int(other.sum())
