"""Does the LLM guide's deficit against the heuristic guide depend on the guidance window? At each T_guide both
guides ran, LLM − heuristic paired by seed on final success, sustained steps to 0.7 (censored at the budget) and the
area under the evaluation curve — `analysis.stats.comparisons`, so mean ± 95 % t-CI, paired t, IQM and P(A better)
as in every other comparison table. Exploratory: asked after the window runs were in, no test was planned for it,
p-values unadjusted.

    python -m prompted_explore.analysis.window_guides   # reads window/runs.csv and window_llm/runs.csv, writes window_llm/llm_vs_heuristic.{csv,md}
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.stats import comparisons, write_comparisons
from prompted_explore.core.project import ROOT

RESULTS = ROOT / "experiments" / "results"
LLM, HEURISTIC = "llm_sac_shaping", "heuristic_sac_shaping"


def label_by_window(runs: pd.DataFrame) -> pd.DataFrame:
    """The guided runs with ``tags.method`` renamed ``<method>@T<t_guide>``, so each window is a "method" to pair."""
    guided = runs[runs["tags.method"].isin([LLM, HEURISTIC])].copy()
    t = pd.to_numeric(guided["params.guidance.t_guide"], errors="raise").astype(int)
    guided["tags.method"] = guided["tags.method"] + "@T" + t.astype(str)
    return guided


def common_windows(runs: pd.DataFrame, min_seeds: int = 2) -> list[int]:
    """The windows at which both guides ran on at least ``min_seeds`` common seeds (a paired test needs two)."""
    windows = []
    for t in sorted({int(m.split("@T")[1]) for m in runs["tags.method"]}):
        seeds = [set(runs.loc[runs["tags.method"] == f"{g}@T{t}", "tags.seed"]) for g in (LLM, HEURISTIC)]
        if len(seeds[0] & seeds[1]) >= min_seeds:
            windows.append(t)
    return windows


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", nargs="+", type=Path,
                    default=[RESULTS / "window" / "runs.csv", RESULTS / "window_llm" / "runs.csv"])
    ap.add_argument("--censor-at", type=float, default=30_000, help="steps given to a run that never sustains 0.7")
    ap.add_argument("--out", type=Path, default=RESULTS / "window_llm")
    args = ap.parse_args(argv)
    runs = label_by_window(pd.concat([pd.read_csv(p) for p in args.runs], ignore_index=True))
    windows = common_windows(runs)
    if not windows:
        raise SystemExit("no window has both guides on two or more common seeds")
    pairs = [(f"{LLM}@T{t}", f"{HEURISTIC}@T{t}") for t in windows]
    write_comparisons(comparisons(runs, pairs, args.censor_at), args.out, "llm_vs_heuristic")


if __name__ == "__main__":
    main()
