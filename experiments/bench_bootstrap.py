"""What the rliable intervals cost, rliable's own loop against the project's vectorised path, side by side.

Every paired comparison in the results folders (analysis.stats.compare) draws two IQM intervals and one
probability-of-improvement interval with 20,000 bootstrap replicates; through rliable/arch that is one Python
call of the statistic per replicate, and it was most of ``make tables``' 35-60 minutes. The vectorised path
draws the same resamples from the same seeded stream and computes the statistic for all replicates at once; this
script times both on the same inputs, interleaved, and says whether their answers are equal as floats.

    python experiments/bench_bootstrap.py                 # 5 and 15 runs, 20,000 replicates, 3 rounds
    python experiments/bench_bootstrap.py --runs 5 --rounds 1 --json
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from prompted_explore.analysis import stats

PATHS = {  # name -> (IQM interval, probability-of-improvement interval)
    "rliable": (stats.rliable_iqm_interval, stats.rliable_probability_of_improvement),
    "vectorised": (stats.iqm_interval, stats.probability_of_improvement),
}


def one_comparison(path: str, x: np.ndarray, y: np.ndarray, reps: int) -> tuple[float, tuple]:
    """The intervals of one paired comparison (both IQMs and P(X > Y)): seconds and the answers."""
    iqm, poi = PATHS[path]
    t0 = time.perf_counter()
    answers = (iqm(x, reps), iqm(y, reps), poi(x, y, reps))
    return time.perf_counter() - t0, answers


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, nargs="+", default=[5, 15], help="runs (seeds) per method")
    ap.add_argument("--reps", type=int, default=stats.BOOTSTRAP_REPS)
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the median is reported")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)  # success rates like Table I's, with ties (236-episode evaluations)
    rows = []
    for n in args.runs:
        x, y = np.round(rng.uniform(0.6, 0.95, n) * 236) / 236, np.round(rng.uniform(0.55, 0.8, n) * 236) / 236
        seconds: dict[str, list[float]] = {p: [] for p in PATHS}
        answers = {}
        for _ in range(args.rounds):
            for path in PATHS:
                s, answers[path] = one_comparison(path, x, y, args.reps)
                seconds[path].append(s)
        med = {p: statistics.median(v) for p, v in seconds.items()}
        rows.append({"runs": n, "reps": args.reps, "rounds": args.rounds, "rliable_s": round(med["rliable"], 3),
                     "vectorised_s": round(med["vectorised"], 4),
                     "ratio": round(med["rliable"] / med["vectorised"], 1),
                     "equal": answers["rliable"] == answers["vectorised"]})
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        print("| runs per method | replicates | rliable, s a comparison | vectorised, s | ratio | answers equal |")
        print("|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['runs']} | {r['reps']:,} | {r['rliable_s']} | {r['vectorised_s']} | {r['ratio']}x | {r['equal']} |")
    return 0 if all(r["equal"] for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
