"""Comparisons RL reviewers expect (Agarwal et al., NeurIPS 2021, ``rliable``), beside mean ± Student-t CI.

For two methods A and B run on the same seeds, per metric: the paired difference A − B by seed (mean and
95 % t-interval: the seeds share scenes and initial networks, so pairing removes that variance), each
method's interquartile mean with a 95 % stratified-bootstrap interval, and the probability of improvement
P(A > B) with its bootstrap interval (rliable). With five seeds an IQM is the mean of the middle ~2.5 runs
and the intervals are wide; the table says n so nobody reads more into it than is there.

Steps to a threshold are censored: a run that never sustains it gets the run's budget (``censor_at``), i.e.
"at least that many steps" — a conservative value that cannot favour the method that fails more often.
Lower is better for steps: the difference stays A − B in steps (negative: A sooner), while "seeds A better"
and the probability of improvement are taken on the negated steps (P(A better) is "A reaches it sooner").

    python -m prompted_explore.analysis.stats --runs-csv experiments/results/attribution/runs.csv \
        --pairs llm_sac_shaping:heuristic_sac_shaping llm_sac_shaping:sac_shaping --out DIR

A pre-registered family of tests (``--family``: pairs whose final success and sustained steps to 0.7 are the
primary tests, as P1–P4 of experiments/protocols/confirm.md) gets Holm–Bonferroni adjusted p-values in
``p_holm``; every other row is reported unadjusted (``p_holm`` empty): it was not a test the protocol made.
Each tested row gets the protocol's verdict (``verdict``, ``decide``): a pair in ``--claimed`` (the paper claims A
is better) is *confirmed* only at adjusted p < α with A better, else *not confirmed*; any other tested pair is
two-sided: *A better*, *B better* or *no difference resolved*.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats as sps

from prompted_explore.analysis.table import mean_ci

# metric name in the report -> (runs.csv column, higher is better)
METRICS = {
    "final success": ("metrics.final/success_rate", True),
    "sustained steps to 0.7": ("curve/sustained_steps_to/0.7", False),
    "area under the eval curve": ("curve/auc", True),
}
BOOTSTRAP_REPS = 20_000
BOOTSTRAP_SEED = 0  # the bootstrap's own generator: the same runs.csv gives the same intervals


def evaluation_standard_error(p: float, episodes: int) -> float:
    """Binomial standard error of one evaluation's success rate (p = 0.7, 30 episodes: 0.084)."""
    return math.sqrt(p * (1.0 - p) / episodes)


def _matrix(x: np.ndarray) -> np.ndarray:
    return np.asarray(x, dtype=float).reshape(-1, 1)  # rliable's (runs x tasks) layout, one task


@contextmanager
def _seeded_numpy_global(seed: int) -> Iterator[None]:
    """rliable 1.2.0's stratified bootstraps draw their indices from numpy's *global* generator
    (``np.random.choice`` in ``update_indices``), ignoring the ``random_state`` they are given (measured: four
    calls with ``RandomState(0)`` gave two different intervals). Seed it for the call and restore it after,
    so the intervals are a function of the data alone and no caller's random stream moves. No ``random_state`` is
    passed: it changes nothing, and arch 7 deprecates it with a FutureWarning on every call."""
    state = np.random.get_state()  # noqa: NPY002  (the global stream rliable draws from, see above)
    np.random.seed(seed)  # noqa: NPY002
    try:
        yield
    finally:
        np.random.set_state(state)  # noqa: NPY002


CONFIDENCE = 0.95
_ALPHA = (1.0 - CONFIDENCE) / 2  # arch's two-sided percentile interval, computed as arch computes it
PERCENTILES = [100 * _ALPHA, 100 * (1.0 - _ALPHA)]


def bootstrap_indices(sizes: tuple[int, ...], reps: int, seed: int = BOOTSTRAP_SEED) -> list[np.ndarray]:
    """The resampling indices of rliable's stratified bootstrap (one task), all replicates at once: per replicate,
    for each sample in order, ``choice(n, n)`` from a legacy generator seeded with ``seed`` — the stream rliable
    draws from the seeded global generator, in the same order. Samples of one size are drawn in one call (the
    legacy generator's ``choice`` is ``randint``, element after element); samples of different sizes interleave
    their draws replicate by replicate, as rliable's do. A private generator: no caller's stream moves."""
    rs = np.random.RandomState(seed)  # noqa: NPY002  (rliable's legacy stream, reproduced)
    if len(set(sizes)) == 1:
        drawn = rs.randint(0, sizes[0], size=(reps, len(sizes), sizes[0]))
        return [drawn[:, k, :] for k in range(len(sizes))]
    out = [np.empty((reps, n), dtype=np.int64) for n in sizes]
    for r in range(reps):
        for idx, n in zip(out, sizes):
            idx[r] = rs.choice(n, n, replace=True)
    return out


def _interval(values: np.ndarray) -> tuple[float, float]:
    lo, hi = np.percentile(values, PERCENTILES)
    return float(lo), float(hi)


def iqm_interval(x: np.ndarray, reps: int = BOOTSTRAP_REPS, seed: int = BOOTSTRAP_SEED) -> tuple[float, float, float]:
    """Interquartile mean of the runs and its 95 % stratified-bootstrap (percentile) interval: rliable's, bit-equal
    (tests/test_stats.py checks it against ``rliable_iqm_interval``), with the statistic computed for every
    replicate at once instead of one Python call each (20,000 calls took ~5 s an interval)."""
    x = np.asarray(x, dtype=float).ravel()
    if len(x) == 0 or np.isnan(x).any():  # rliable's own answer (nan) where the fast path has nothing to add
        return rliable_iqm_interval(x, reps, seed)
    from scipy.stats import trim_mean

    (idx,) = bootstrap_indices((len(x),), reps, seed)
    low = int(0.25 * len(x))  # scipy's trim_mean(0.25): the partition and slice it takes, along each replicate
    samples = np.partition(x[idx], (low, len(x) - low - 1), axis=1)
    return (float(trim_mean(_matrix(x), proportiontocut=0.25, axis=None)),
            *_interval(np.mean(samples[:, low:len(x) - low], axis=1)))


def probability_of_improvement(x: np.ndarray, y: np.ndarray, reps: int = BOOTSTRAP_REPS,
                               seed: int = BOOTSTRAP_SEED) -> tuple[float, float, float]:
    """P(X > Y) (Mann-Whitney, ties count half) and its 95 % stratified-bootstrap interval: rliable's, bit-equal
    (checked against ``rliable_probability_of_improvement``); U counted over all pairs of every replicate at once
    (exact in floating point: a sum of halves), as scipy's rank sum gives it."""
    x, y = np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
    if len(x) == 0 or len(y) == 0 or np.isnan(x).any() or np.isnan(y).any():
        return rliable_probability_of_improvement(x, y, reps, seed)
    ix, iy = bootstrap_indices((len(x), len(y)), reps, seed)

    def p_of(a: np.ndarray, b: np.ndarray) -> np.ndarray:  # (replicates, runs) each -> P(A > B) per replicate
        pairs_a, pairs_b = a[:, :, None], b[:, None, :]
        return ((pairs_a > pairs_b).sum(axis=(1, 2)) + 0.5 * (pairs_a == pairs_b).sum(axis=(1, 2))) / (len(x) * len(y))

    return float(p_of(x[None, :], y[None, :])[0]), *_interval(p_of(x[ix], y[iy]))


def rliable_iqm_interval(x: np.ndarray, reps: int = BOOTSTRAP_REPS,
                         seed: int = BOOTSTRAP_SEED) -> tuple[float, float, float]:
    """``iqm_interval`` through rliable itself (arch's bootstrap loop): the reference the fast path must equal."""
    from rliable import library, metrics

    with _seeded_numpy_global(seed):
        point, interval = library.get_interval_estimates(
            {"x": _matrix(x)}, lambda s: np.array([metrics.aggregate_iqm(s)]), reps=reps)
    return float(point["x"][0]), float(interval["x"][0, 0]), float(interval["x"][1, 0])


def rliable_probability_of_improvement(x: np.ndarray, y: np.ndarray, reps: int = BOOTSTRAP_REPS,
                                       seed: int = BOOTSTRAP_SEED) -> tuple[float, float, float]:
    """``probability_of_improvement`` through rliable itself: the reference the fast path must equal."""
    from rliable import library, metrics

    with _seeded_numpy_global(seed):
        point, interval = library.get_interval_estimates(
            {"xy": (_matrix(x), _matrix(y))}, lambda a, b: np.array([metrics.probability_of_improvement(a, b)]),
            reps=reps)
    return float(point["xy"][0]), float(interval["xy"][0, 0]), float(interval["xy"][1, 0])


@dataclass(frozen=True)
class Comparison:
    """One metric, A against B, on the seeds both have."""

    a: str
    b: str
    metric: str
    seeds: tuple[int, ...]
    mean_a: float
    mean_b: float
    diff: float            # mean of the per-seed differences A − B, in the metric's units (steps: < 0 is A sooner)
    diff_ci: float         # half-width of its 95 % Student-t interval
    p_value: float         # two-sided paired t-test of "no difference" (unadjusted; holm() adjusts a family)
    a_wins: int            # seeds where A is better
    iqm_a: tuple[float, float, float]
    iqm_b: tuple[float, float, float]
    poi: tuple[float, float, float]  # P(A better than B), with its interval


def by_seed(runs: pd.DataFrame, method: str, column: str, censor_at: float | None) -> pd.Series:
    """One value per seed for ``method`` (a seed present twice is refused), censored where missing."""
    rows = runs[runs["tags.method"] == method]
    seeds = rows["tags.seed"].astype(int)
    if seeds.duplicated().any():
        raise ValueError(f"{method}: seeds {sorted(seeds[seeds.duplicated()].tolist())} appear twice")
    if column not in rows:
        raise ValueError(f"{method}: the runs have no column {column!r} (runs.csv of make reproduce-table carries it)")
    values = pd.Series(pd.to_numeric(rows[column], errors="coerce").to_numpy(dtype=float), index=seeds.to_numpy())
    if censor_at is not None:
        values = values.fillna(censor_at)  # never reached: censored at the budget
    elif values.isna().any():  # a final success is never missing in a FINISHED run: a broken row, not a result
        raise ValueError(f"{method}: {column} is missing or not a number for seeds {sorted(values.index[values.isna()].tolist())}; "
                         "fix or drop those rows (a run that did not finish has no final evaluation)")
    return values.sort_index()


def compare(runs: pd.DataFrame, a: str, b: str, metric: str, censor_at: float,
            reps: int = BOOTSTRAP_REPS) -> Comparison:
    """A against B on one metric of ``METRICS``, paired by seed."""
    column, higher_better = METRICS[metric]
    censor = None if higher_better else censor_at
    va, vb = by_seed(runs, a, column, censor), by_seed(runs, b, column, censor)
    seeds = tuple(int(s) for s in va.index.intersection(vb.index))
    if len(seeds) < 2:
        raise ValueError(f"{a} vs {b}: {len(seeds)} common seeds; a paired comparison needs two or more")
    xa, xb = va.loc[list(seeds)].to_numpy(), vb.loc[list(seeds)].to_numpy()
    sign = 1.0 if higher_better else -1.0
    diff, half, _ = mean_ci(sign * (xa - xb))
    d = xa - xb
    p = float(sps.ttest_rel(xa, xb).pvalue) if np.any(d != d[0]) else (1.0 if d[0] == 0 else 0.0)
    return Comparison(a, b, metric, seeds, float(xa.mean()), float(xb.mean()), sign * diff, half, p,
                      int(np.sum(sign * (xa - xb) > 0)), iqm_interval(xa, reps), iqm_interval(xb, reps),
                      probability_of_improvement(sign * xa, sign * xb, reps))


def holm(p_values: list[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values for a family of tests (the confirmation's primary comparisons)."""
    order = np.argsort(p_values)
    m, adjusted, running = len(p_values), [0.0] * len(p_values), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p_values[i]))
        adjusted[i] = running
    return adjusted


PRIMARY_METRICS = ("final success", "sustained steps to 0.7")  # the protocol's tested metrics; AUC is secondary


ALPHA = 0.05  # the protocol's family-wise level (experiments/protocols/confirm.md)


def decide(p_holm: float, a_better: bool, claimed: bool, alpha: float = ALPHA) -> str:
    """The pre-registered decision for one tested comparison (confirm.md, *Decision rule*); "" if untested.
    Not confirmed is no evidence of no effect: it says the five seeds did not resolve one."""
    if math.isnan(p_holm):
        return ""
    if claimed:
        return "confirmed" if p_holm < alpha and a_better else "not confirmed"
    if p_holm >= alpha:
        return "no difference resolved"
    return "A better" if a_better else "B better"


def comparisons(runs: pd.DataFrame, pairs: list[tuple[str, str]], censor_at: float,
                reps: int = BOOTSTRAP_REPS, family: list[tuple[str, str]] = (),
                claimed: list[tuple[str, str]] = ()) -> pd.DataFrame:
    """Every pair on every metric, one row each (the CSV the report is built from); ``family``'s pairs on
    ``PRIMARY_METRICS`` are one family of tests, Holm-adjusted together (``p_holm``, NaN outside it), each with
    its ``verdict`` (``claimed``: the family's pairs where A is claimed better, tested one-directionally)."""
    if any(c not in family for c in claimed):
        raise ValueError(f"claimed pairs {[f'{a}:{b}' for a, b in claimed if (a, b) not in family]} are not in --family")
    missing = [f"{a}:{b}" for a, b in family if (a, b) not in pairs]
    if missing:
        raise ValueError(f"family pairs {missing} are not among --pairs; a tested pair must be compared")
    rows = []
    for a, b in pairs:
        for metric in METRICS:
            c = compare(runs, a, b, metric, censor_at, reps)
            rows.append({"a": c.a, "b": c.b, "metric": c.metric, "n": len(c.seeds),
                         "seeds": " ".join(map(str, c.seeds)), "mean_a": c.mean_a, "mean_b": c.mean_b,
                         "diff_a_minus_b": c.diff, "diff_ci95": c.diff_ci, "p_paired_t": c.p_value,
                         "a_better_seeds": c.a_wins,
                         "iqm_a": c.iqm_a[0], "iqm_a_lo": c.iqm_a[1], "iqm_a_hi": c.iqm_a[2],
                         "iqm_b": c.iqm_b[0], "iqm_b_lo": c.iqm_b[1], "iqm_b_hi": c.iqm_b[2],
                         "poi_a_better": c.poi[0], "poi_lo": c.poi[1], "poi_hi": c.poi[2]})
    df = pd.DataFrame(rows)
    primary = np.array([(a, b) in family and m in PRIMARY_METRICS for a, b, m in zip(df["a"], df["b"], df["metric"])],
                       dtype=bool)
    df["p_holm"] = np.nan
    if primary.any():
        df.loc[primary, "p_holm"] = holm(df.loc[primary, "p_paired_t"].tolist())
    higher = df["metric"].map(lambda m: METRICS[m][1])
    a_better = np.where(higher, df["diff_a_minus_b"] > 0, df["diff_a_minus_b"] < 0)
    df["verdict"] = [decide(p, bool(better), (a, b) in claimed)
                     for p, better, a, b in zip(df["p_holm"], a_better, df["a"], df["b"])]
    return df


def _fmt(v: float, metric: str) -> str:
    if math.isnan(v):
        return "–"
    return f"{v:,.0f}" if "steps" in metric else (f"{100 * v:.1f}" if metric == "final success" else f"{v:.3f}")


def to_markdown(df: pd.DataFrame) -> str:
    """The comparison table: success in %, steps in env steps, AUC in success-rate units."""
    lines = ["| A | B | metric | n | A | B | A − B (95 % t-CI) | paired t p | Holm p (tested family) | verdict | "
             "seeds A better | IQM A [95 % CI] | IQM B [95 % CI] | P(A better) [95 % CI] |", "|---" * 14 + "|"]
    for r in df.itertuples():
        m = r.metric
        holm_p = "–" if math.isnan(getattr(r, "p_holm", math.nan)) else f"{r.p_holm:.3f}"
        lines.append(
            f"| {r.a} | {r.b} | {m} | {r.n} | {_fmt(r.mean_a, m)} | {_fmt(r.mean_b, m)} | "
            f"{_fmt(r.diff_a_minus_b, m)} ± {_fmt(r.diff_ci95, m)} | {r.p_paired_t:.3f} | {holm_p} | "
            f"{getattr(r, 'verdict', '') or '–'} | "
            f"{r.a_better_seeds}/{r.n} | "
            f"{_fmt(r.iqm_a, m)} [{_fmt(r.iqm_a_lo, m)}, {_fmt(r.iqm_a_hi, m)}] | "
            f"{_fmt(r.iqm_b, m)} [{_fmt(r.iqm_b_lo, m)}, {_fmt(r.iqm_b_hi, m)}] | "
            f"{r.poi_a_better:.2f} [{r.poi_lo:.2f}, {r.poi_hi:.2f}] |")
    return "\n".join(lines)


def write_comparisons(df: pd.DataFrame, out: Path, stem: str) -> None:
    """``<stem>.{csv,md}`` in ``out`` (created), and the table printed: what every comparison CLI leaves behind."""
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / f"{stem}.csv", index=False)
    (out / f"{stem}.md").write_text(to_markdown(df) + "\n")
    print(to_markdown(df))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs-csv", nargs="+", required=True, type=Path)
    ap.add_argument("--pairs", nargs="+", required=True, help="A:B, e.g. llm_sac_shaping:heuristic_sac_shaping")
    ap.add_argument("--family", nargs="*", default=[], help="A:B pairs whose final success and sustained steps "
                    "are the pre-registered tests (Holm-adjusted together)")
    ap.add_argument("--claimed", nargs="*", default=[], help="family pairs where A is claimed better (tested in that "
                    "direction: confirmed / not confirmed); the others are two-sided")
    ap.add_argument("--censor-at", type=float, default=30_000, help="steps given to a run that never sustains 0.7")
    ap.add_argument("--reps", type=int, default=BOOTSTRAP_REPS, help="bootstrap replications")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    runs = pd.concat([pd.read_csv(p) for p in args.runs_csv], ignore_index=True)
    pairs = [tuple(p.split(":", 1)) for p in args.pairs]
    family = [tuple(p.split(":", 1)) for p in args.family]
    claimed = [tuple(p.split(":", 1)) for p in args.claimed]
    write_comparisons(comparisons(runs, pairs, args.censor_at, args.reps, family, claimed), args.out, "comparisons")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
