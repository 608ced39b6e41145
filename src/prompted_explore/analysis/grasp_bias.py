"""The paper's central diagnosis, per occlusion level: does a SAC policy trained on the sparse task
reward over-use grasps, and does push-first shaping remove that bias without the opposite one?

For every method present (sparse and shaped, with and without the LLM; the gate for comparison) this
reads each run's final evaluation — the push and grasp counts overall and per occlusion level that
``final/pushes[/<level>]`` and ``final/grasps[/<level>]`` carry — and gives, per level, the mean over
seeds (± the 95 % Student-t half-width) of the push share of the executed primitives and of the
success rate. A grasp bias shows as a low push share where pushes are needed (high occlusion) with a
low success there; the opposite bias as a high push share in low-occlusion scenes, where one grasp
suffices.

    python -m prompted_explore.analysis.grasp_bias --tracking-uri sqlite:///outputs/mlflow.db \\
        --budget paper [--commit 0a6226a] [--out experiments/results/<folder>]
    python -m prompted_explore.analysis.grasp_bias --runs-csv experiments/results/archive/paper/runs.csv other/runs.csv

``--runs-csv`` reads exported ``runs.csv`` files (as ``analysis.table``) instead of a store: the files are
the selection, so ``--budget`` and ``--commit`` do not apply to them.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.table import load_runs, mean_ci, runs_from_csv, write_formats
from prompted_explore.envs.scene import LEVELS

METHODS = ("sac_sparse", "sac_shaping", "llm_sac_sparse", "llm_sac_shaping", "llm_sac_ppo_gate")
LEVEL_KEYS = ("",) + tuple(f"/{level}" for level in LEVELS)  # "" is every level together


def _push_share(run: pd.Series, key: str) -> float:
    pushes, grasps = run.get(f"metrics.final/pushes{key}"), run.get(f"metrics.final/grasps{key}")
    if pushes is None or grasps is None or (isinstance(pushes, float) and math.isnan(pushes)):
        return float("nan")
    total = pushes + grasps
    return 100.0 * pushes / total if total else float("nan")


def _pm(mean: float, half: float) -> str:
    if math.isnan(mean):
        return "–"
    return f"{mean:.1f}" if math.isnan(half) else f"{mean:.1f} ± {half:.1f}"


def grasp_bias_table(runs: pd.DataFrame, methods: tuple[str, ...] = METHODS) -> pd.DataFrame:
    """One row per method present: seeds, and per level (all, low, medium, high) the push share of the
    final evaluation's primitives and the success rate, each as mean and CI half-width over seeds."""
    rows = []
    for method in methods:
        g = runs[runs["tags.method"] == method] if len(runs) else runs
        if not len(g):
            continue
        row: dict = {"method": method, "seeds": len(g)}
        for key in LEVEL_KEYS:
            name = key.strip("/") or "all"
            share = mean_ci([_push_share(r, key) for _, r in g.iterrows()])
            col = f"metrics.final/success_rate{key}"
            success = mean_ci((g[col] * 100).tolist() if col in g else [])
            row |= {f"push_pct_{name}": share[0], f"push_ci95_{name}": share[1],
                    f"success_pct_{name}": success[0], f"success_ci95_{name}": success[1]}
        rows.append(row)
    return pd.DataFrame(rows)


def to_markdown(t: pd.DataFrame) -> str:
    names = ["all"] + list(LEVELS)
    head = ("| method | seeds | " + " | ".join(f"push % {n}" for n in names) + " | "
            + " | ".join(f"success % {n}" for n in names) + " |")
    lines = [head, "|" + "---|" * (2 + 2 * len(names))]
    for _, r in t.iterrows():
        shares = [_pm(r[f"push_pct_{n}"], r[f"push_ci95_{n}"]) for n in names]
        success = [_pm(r[f"success_pct_{n}"], r[f"success_ci95_{n}"]) for n in names]
        lines.append(f"| {r['method']} | {int(r['seeds'])} | " + " | ".join(shares + success) + " |")
    return "\n".join(lines)


def write_grasp_bias(t: pd.DataFrame, out: Path) -> dict[str, Path]:
    return write_formats(t, out, "grasp_bias", to_markdown(t))


def select_runs(runs: pd.DataFrame, budget: str, commit: str | None) -> pd.DataFrame:
    """The finished runs of one budget (and, if given, of one commit: a prefix of ``git_commit``)."""
    if not len(runs):
        return runs
    keep = runs["params.budget.name"] == budget if "params.budget.name" in runs else pd.Series(False, runs.index)
    if commit:
        keep &= runs.get("tags.git_commit", pd.Series("", runs.index)).fillna("").str.startswith(commit)
    return runs[keep].drop_duplicates("tags.config_hash", keep="first")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracking-uri", default=None)
    ap.add_argument("--runs-csv", type=Path, nargs="+", default=None, help="exported runs.csv files instead of a store")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--budget", default="paper")
    ap.add_argument("--commit", default=None, help="only runs made at this commit (prefix)")
    ap.add_argument("--out", type=Path, default=None, help="write grasp_bias.{md,csv,tex} here")
    args = ap.parse_args(argv)
    if args.runs_csv:
        runs = runs_from_csv(args.runs_csv)
    elif args.tracking_uri:
        runs = select_runs(load_runs(args.tracking_uri, args.experiment), args.budget, args.commit)
    else:
        ap.error("give --tracking-uri or --runs-csv")
    t = grasp_bias_table(runs)
    print(to_markdown(t))
    if args.out is not None:
        write_grasp_bias(t, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
