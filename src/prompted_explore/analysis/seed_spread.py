"""The paper's "lower seed variance" claim: each method's spread over training seeds, against the unguided row.

The paper says the LLM-guided variants "exhibit lower seed variance". Per method: the standard deviation of its
final success over seeds with a 95 % chi-square interval (normal theory: with five seeds the interval spans about
0.6x to 2.9x the estimate), its ratio to the reference's (SAC + shaping), and — since both ran on the same seeds,
which share scenes and initial networks — the Pitman–Morgan test of equal variances for *paired* samples (the
correlation of X + Y with X − Y is zero exactly when var X = var Y). Two-sided, unadjusted, reported beside the
tables: the project's pre-registered tests are the confirmation's (experiments/protocols/confirm.md). Five seeds
resolve only a large ratio; "not resolved" is the expected answer for a modest one.

    python -m prompted_explore.analysis.seed_spread --runs-csv experiments/results/confirmation/runs.csv --out DIR
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats as sps

from prompted_explore.analysis.stats import by_seed

COLUMN = "metrics.final/success_rate"


def sd_interval(x: np.ndarray, confidence: float = 0.95) -> tuple[float, float, float]:
    """Sample standard deviation and its chi-square interval (NaN below two values)."""
    n = len(x)
    if n < 2:
        return math.nan, math.nan, math.nan
    sd, a = float(np.std(x, ddof=1)), (1 - confidence) / 2
    return sd, sd * math.sqrt((n - 1) / sps.chi2.ppf(1 - a, n - 1)), sd * math.sqrt((n - 1) / sps.chi2.ppf(a, n - 1))


def pitman_morgan(x: np.ndarray, y: np.ndarray) -> float:
    """Two-sided p of var X = var Y for paired samples (NaN below three pairs; 1 where X ± Y is constant)."""
    n = len(x)
    if n < 3:
        return math.nan
    s, d = x + y, x - y
    if np.ptp(s) == 0 or np.ptp(d) == 0:
        return 1.0
    r = float(np.corrcoef(s, d)[0, 1])
    if abs(r) >= 1:
        return 0.0
    t = r * math.sqrt((n - 2) / (1 - r * r))
    return float(2 * sps.t.sf(abs(t), n - 2))


def spread_table(runs: pd.DataFrame, methods: list[str], reference: str = "sac_shaping") -> pd.DataFrame:
    """One row per method present: seeds, SD of final success (percentage points) with its interval, the ratio
    to the reference's SD on the seeds both have, and the paired test's p."""
    present = set(runs["tags.method"]) if "tags.method" in runs else set()
    ref = by_seed(runs, reference, COLUMN, None) * 100 if reference in present else pd.Series(dtype=float)
    rows = []
    for m in [m for m in methods if m in present]:
        v = by_seed(runs, m, COLUMN, None) * 100
        sd, lo, hi = sd_interval(v.to_numpy())
        common = v.index.intersection(ref.index)
        x, y = v.loc[common].to_numpy(), ref.loc[common].to_numpy()
        ref_sd = float(np.std(y, ddof=1)) if len(y) > 1 else math.nan
        pair_sd = float(np.std(x, ddof=1)) if len(x) > 1 else math.nan
        rows.append({"method": m, "seeds": len(v), "sd_pp": sd, "sd_lo": lo, "sd_hi": hi, "paired_seeds": len(common),
                     "sd_ratio_to_reference": pair_sd / ref_sd if m != reference and ref_sd else math.nan,
                     "p_pitman_morgan": pitman_morgan(x, y) if m != reference else math.nan})
    return pd.DataFrame(rows, columns=["method", "seeds", "sd_pp", "sd_lo", "sd_hi", "paired_seeds",
                                       "sd_ratio_to_reference", "p_pitman_morgan"])


def to_markdown(df: pd.DataFrame, reference: str = "sac_shaping") -> str:
    def f(v: float, digits: int = 1) -> str:
        return "–" if math.isnan(v) else f"{v:.{digits}f}"

    lines = [f"Seed spread of final success (percentage points; ratio and paired Pitman–Morgan test against "
             f"{reference} on the seeds both have; `analysis/seed_spread.py`):", "",
             "| method | seeds | SD [95 % CI] | paired seeds | SD ratio to reference | Pitman–Morgan p |",
             "|---|---|---|---|---|---|"]
    for r in df.itertuples():
        lines.append(f"| {r.method} | {r.seeds} | {f(r.sd_pp)} [{f(r.sd_lo)}, {f(r.sd_hi)}] | {r.paired_seeds} | "
                     f"{f(r.sd_ratio_to_reference, 2)} | {f(r.p_pitman_morgan, 3)} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs-csv", nargs="+", required=True, type=Path, help="runs.csv of make reproduce-table")
    ap.add_argument("--methods", nargs="+", default=None, help="default: every method in the files")
    ap.add_argument("--reference", default="sac_shaping")
    ap.add_argument("--t-guide", type=int, default=5000, help="the guided runs' window kept (runs.csv of a window part "
                    "holds several per seed; unguided runs, T = 0, are always kept)")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    runs = pd.concat([pd.read_csv(p) for p in args.runs_csv], ignore_index=True)
    if "params.guidance.t_guide" in runs:
        t = pd.to_numeric(runs["params.guidance.t_guide"], errors="coerce").fillna(0)
        runs = runs[t.isin([0, args.t_guide])]
    df = spread_table(runs, args.methods or list(dict.fromkeys(runs["tags.method"])), args.reference)
    args.out.mkdir(parents=True, exist_ok=True)
    df.to_csv(args.out / "seed_spread.csv", index=False)
    (args.out / "seed_spread.md").write_text(to_markdown(df, args.reference) + "\n")
    print(to_markdown(df, args.reference))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
