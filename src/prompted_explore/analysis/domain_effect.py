"""Does a run's numeric domain move its result? One method, one seed, two CPUs, paired by seed.

The same seed follows another floating-point path on a CPU whose torch kernels round otherwise
(docs/reproducibility.md; ``experiments.numeric_domain``): the runs agree up to the first SAC update and part from
there. Whether that is only a re-draw of the seed's noise — harmless to a table that mixes domains — or a shift of
the method's level is a measurable question: run a method's seeds in both domains and compare them paired by seed
(``stats.compare``: the seeds share scenes, initial networks and, up to the first update, the trajectory). Every
row is reported two-sided and unadjusted; no domain is claimed better. Five seeds resolve only a shift larger than
the seeds' own spread, so "no difference resolved" is the expected answer even if the domains differ a little.

    python -m prompted_explore.analysis.domain_effect \
        --runs-csv experiments/results/table1/runs.csv experiments/results/numeric_domain/runs.csv \
        --methods sac_shaping --out DIR

Each runs.csv needs reproduce's ``numeric_domain`` column; a run in several files counts once (by run_id).
"""

from __future__ import annotations

import argparse
from itertools import combinations
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.stats import comparisons, write_comparisons


def by_domain(runs: pd.DataFrame, methods: list[str]) -> pd.DataFrame:
    """The methods' runs, each relabelled ``<method>@<domain>`` so ``stats.comparisons`` compares domains."""
    if "numeric_domain" not in runs:
        raise ValueError("runs.csv has no numeric_domain column (reproduce writes it since 60f6396)")
    if runs["numeric_domain"].isna().any():
        raise ValueError(f"{int(runs['numeric_domain'].isna().sum())} runs have no numeric_domain (reproduce writes "
                         "'unrecorded' where it cannot tell); fill it before comparing domains")
    rows = runs[runs["tags.method"].isin(methods)].drop_duplicates("run_id").copy()
    rows["tags.method"] = rows["tags.method"] + "@" + rows["numeric_domain"].astype(str)
    return rows


def domain_pairs(rows: pd.DataFrame, methods: list[str]) -> list[tuple[str, str]]:
    """Every pair of one method's domains with two or more seeds in common (sorted: the same input, the same rows)."""
    seeds = {m: set(g["tags.seed"].astype(int)) for m, g in rows.groupby("tags.method")}
    pairs = []
    for method in methods:
        labels = sorted(m for m in seeds if m.rsplit("@", 1)[0] == method)
        pairs += [(a, b) for a, b in combinations(labels, 2) if len(seeds[a] & seeds[b]) >= 2]
    return pairs


def domain_effect(runs: pd.DataFrame, methods: list[str], censor_at: float = 30_000,
                  reps: int = 20_000) -> pd.DataFrame:
    """Per method, every pair of its domains on every metric, paired by seed (``stats.comparisons`` rows)."""
    rows = by_domain(runs, methods)
    pairs = domain_pairs(rows, methods)
    if not pairs:
        raise ValueError(f"no method of {methods} has two numeric domains with two or more seeds in common")
    return comparisons(rows, pairs, censor_at, reps)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs-csv", nargs="+", required=True, type=Path)
    ap.add_argument("--methods", nargs="+", required=True)
    ap.add_argument("--censor-at", type=float, default=30_000, help="steps given to a run that never sustains 0.7")
    ap.add_argument("--reps", type=int, default=20_000, help="bootstrap replications")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    runs = pd.concat([pd.read_csv(p) for p in args.runs_csv], ignore_index=True)
    write_comparisons(domain_effect(runs, args.methods, args.censor_at, args.reps), args.out, "domain_effect")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
