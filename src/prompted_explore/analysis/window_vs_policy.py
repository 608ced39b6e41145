"""Does a guided row surpass the policy that guided it? Each window's final success against the heuristic policy's on
the same seed's final evaluation (experiments/results/reference_policies/), paired by seed (mean ± 95 % t-CI, a
two-sided paired t-test, seeds above). Exploratory: asked after the window runs were in, no test was planned for it.

    python -m prompted_explore.analysis.window_vs_policy   # reads window/runs.csv, reference_policies/reference_runs.csv
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from prompted_explore.core.project import ROOT

RESULTS = ROOT / "experiments" / "results"


def per_window(runs: pd.DataFrame, policy: pd.Series) -> pd.DataFrame:
    """One row per T_guide: the paired difference guided run − policy (points) over the seeds both have."""
    t = pd.to_numeric(runs["params.guidance.t_guide"], errors="coerce").fillna(0).astype(int)
    runs = runs.assign(t_guide=t.where(runs["tags.method"] != "sac_shaping", 0))
    rows = []
    for window, g in runs.groupby("t_guide"):
        d = (g.set_index("tags.seed")["metrics.final/success_rate"] * 100 - policy).dropna()
        half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else float("nan")
        p = stats.ttest_1samp(d, 0).pvalue if len(d) > 1 else float("nan")
        rows.append({"t_guide": int(window), "seeds": len(d), "diff_points": d.mean(), "ci95": half, "p": p,
                     "seeds_above": int((d > 0).sum()), "per_seed": ", ".join(f"{x:+.1f}" for x in d)})
    return pd.DataFrame(rows)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=Path, default=RESULTS / "window" / "runs.csv")
    ap.add_argument("--reference", type=Path, default=RESULTS / "reference_policies" / "reference_runs.csv")
    ap.add_argument("--out", type=Path, default=RESULTS / "window" / "vs_heuristic_policy.md")
    args = ap.parse_args(argv)
    ref = pd.read_csv(args.reference)
    policy = ref[ref["policy"] == "heuristic"].set_index("seed")["final/success_rate"] * 100
    df = per_window(pd.read_csv(args.runs), policy)
    lines = ["| T_guide | seeds | guided − heuristic policy, final success (points, 95 % t-CI) | paired t p | seeds above "
             "| per seed |", "|---|---|---|---|---|---|"]
    lines += [f"| {r.t_guide:,} | {r.seeds} | {r.diff_points:+.1f} ± {r.ci95:.1f} | {r.p:.3f} | {r.seeds_above}/{r.seeds} "
              f"| {r.per_seed} |" for r in df.itertuples()]
    args.out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
