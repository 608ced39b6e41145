"""Table I from the MLflow store: final success rate and average primitives per successful episode,
mean and 95 % confidence interval over seeds (Student t), the number of seeds, the paper's figures
beside ours, and a per-occlusion-level breakdown; one row per method **and budget** (a quick run is
never averaged with a paper run). Written as Markdown, CSV and LaTeX.

    python -m prompted_explore.analysis.table --tracking-uri sqlite:///outputs/mlflow.db --out experiments/results
    python -m prompted_explore.analysis.table --tracking-uri http://127.0.0.1:5000 --out outputs/results  # a server
    python -m prompted_explore.analysis.table --runs-csv experiments/results/archive/paper/runs.csv other/runs.csv --out ...

``--runs-csv`` builds the table from the per-run summaries a reproduction exports (``runs.csv``) instead of
a store: seeds run into different stores (another machine, a store that is gone) combine into one table,
and the committed files alone are enough to check it. A method and seed present twice is refused.
"""

from __future__ import annotations

import argparse
import math
from importlib.resources import files
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from prompted_explore.tracking.mlflow_store import configured_tracking_uri

# Table I rows: our method name -> the paper's label
TABLE_I = {
    "llm_sac_shaping": "LLM+SAC + reward shaping",
    "llm_sac_ppo_gate": "LLM+SAC + PPO gate",
    "sac_shaping": "SAC + reward shaping (no LLM)",
}
LEVELS = ("low", "medium", "high")
# Reference rows, no learning (prompted_explore.campaign.reference_policies): the policy on the same final evaluation
REFERENCE_POLICIES = {
    "heuristic_policy": "heuristic policy (no learning)",
    "random_policy": "random valid primitive (no learning)",
}


def reference_runs(path: Path, budget: str, seeds: list[int]) -> pd.DataFrame:
    """The reference policies' per-seed final evaluations (``reference_runs.csv``) as runs-frame rows
    (``tags.method`` = ``<policy>_policy``, ``metrics.final/...``), for ``seeds`` only: each seed's row is that
    seed's final evaluation set, so it sits in a table of the same seeds."""
    df = pd.read_csv(path)
    df = df[df["seed"].isin(seeds)]
    out = df[[c for c in df.columns if c.startswith("final/")]].add_prefix("metrics.")
    return out.assign(**{"tags.method": df["policy"] + "_policy", "tags.seed": df["seed"], BUDGET: budget,
                         "run_id": "reference:" + df["policy"] + ":" + df["seed"].astype(str)})


def paper_reference() -> dict:
    """The paper's reported numbers (a copy of shared/paper/reference.yaml shipped as package data)."""
    return yaml.safe_load(files("prompted_explore.analysis").joinpath("paper_reference.yaml").read_text())


def mean_ci(values, confidence: float = 0.95) -> tuple[float, float, int]:
    """Mean, half-width of the two-sided Student-t interval, and n (NaNs dropped; n < 2: no interval)."""
    from scipy import stats

    x = np.asarray([v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))], dtype=float)
    n = len(x)
    if n == 0:
        return float("nan"), float("nan"), 0
    if n == 1:
        return float(x[0]), float("nan"), 1
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * x.std(ddof=1) / math.sqrt(n)
    return float(x.mean()), float(half), n


def load_runs(tracking_uri: str, experiment: str = "prompted-explore") -> pd.DataFrame:
    """Finished training runs (sweep parents excluded), one row per run. ``tracking_uri`` is a SQLite
    file, a tracking server (``http://host:port``, checked to answer before MLflow's long retries) or run
    records on disk (a folder of them or a ``records.txt`` manifest: ``tracking.run_records``)."""
    from prompted_explore.tracking.run_records import source_frame

    df = source_frame(tracking_uri, experiment)
    if df.empty:
        return df
    if "tags.sweep" in df:
        df = df[df["tags.sweep"] != "true"]
    return df[df.get("tags.method").notna()] if "tags.method" in df else df.iloc[0:0]


def at_default_window(runs: pd.DataFrame) -> pd.DataFrame:
    """Runs at their budget's guidance window (or unguided): drops the T_guide sweep's other windows.

    Unguided is ``guidance=off`` or a zero window, as in run_identity. conf/guidance/off.yaml's
    ``name: off`` is YAML for False, so real runs carry the param "False", not "off"."""
    cols = ("params.guidance.name", "params.guidance.t_guide", "params.budget.t_guide")
    if runs.empty or not all(c in runs for c in cols):
        return runs
    t_guide = pd.to_numeric(runs[cols[1]], errors="coerce")
    unguided = runs[cols[0]].astype(str).isin(["off", "False"]) | (t_guide <= 0)
    keep = unguided | (runs[cols[1]].astype(str) == runs[cols[2]].astype(str))
    return runs[keep]


BUDGET = "params.budget.name"


def by_budget(runs: pd.DataFrame) -> list[tuple[str, pd.DataFrame]]:
    """The runs split by budget (``params.budget.name``; "–" where a run lacks it): a quick run and a
    paper run of one method are never averaged into one cell."""
    if runs.empty or BUDGET not in runs:
        return [("–", runs)]
    names = runs[BUDGET].fillna("–").astype(str)
    return [(b, runs[names == b]) for b in sorted(names.unique())]


RUN_KEY = ("tags.method", "tags.seed")


def runs_from_csv(paths: list[Path]) -> pd.DataFrame:
    """The exported per-run summaries of several reproductions as one runs frame (as ``load_runs``)."""
    frames = []
    for path in paths:
        df = pd.read_csv(path)
        missing = [c for c in (*RUN_KEY, "metrics.final/success_rate") if c not in df]
        if missing:
            raise SystemExit(f"{path}: not a runs.csv export, it lacks {', '.join(missing)}")
        frames.append(df.assign(source=str(path)))
    runs = pd.concat(frames, ignore_index=True)
    key = [*RUN_KEY, *([BUDGET] if BUDGET in runs else [])]
    twice = runs[runs.duplicated(key, keep=False)]
    if not twice.empty:
        pairs = sorted({f"{m} seed {s}" for m, s in zip(twice["tags.method"], twice["tags.seed"])})
        raise SystemExit(f"the same run in more than one file: {', '.join(pairs)} (one file per seed set)")
    return runs


def table_one(runs: pd.DataFrame, methods: dict = TABLE_I) -> pd.DataFrame:
    """One row per method and budget (every method shown, with 0 seeds where it has no run)."""
    ref = {r["method"]: r for r in paper_reference()["table_1"]}
    rows = []
    for budget, in_budget in by_budget(runs):
        for method, label in methods.items():
            sub = in_budget[in_budget["tags.method"] == method] if not in_budget.empty else in_budget
            rows.append({**_row(sub, ref.get(label, {})), "method": label, "key": method, "budget": budget})
    return pd.DataFrame(rows)


def _row(sub: pd.DataFrame, ref: dict) -> dict:
    s_mean, s_ci, n = mean_ci((sub["metrics.final/success_rate"] * 100).tolist() if n_col(sub, "metrics.final/success_rate") else [])
    # a seed with no successful episode has no average: this cell may stand on fewer seeds
    a_mean, a_ci, n_a = mean_ci(sub["metrics.final/avg_steps"].tolist() if n_col(sub, "metrics.final/avg_steps") else [])
    row = {"seeds": n, "success_pct": s_mean, "success_ci95": s_ci, "avg_steps": a_mean, "avg_steps_ci95": a_ci,
           "avg_steps_seeds": n_a, "paper_success_pct": ref.get("success_rate_pct", float("nan")),
           "paper_avg_steps": ref.get("avg_steps", float("nan"))}
    for level in LEVELS:
        col = f"metrics.final/success_rate/{level}"
        m, c, _ = mean_ci((sub[col] * 100).tolist() if n_col(sub, col) else [])
        row[f"success_pct/{level}"] = m
        row[f"success_ci95/{level}"] = c
    return row


def n_col(df: pd.DataFrame, col: str) -> bool:
    return col in df.columns and len(df) > 0


def _pm(m: float, c: float, digits: int = 1) -> str:
    if math.isnan(m):
        return "–"
    return f"{m:.{digits}f}" if math.isnan(c) else f"{m:.{digits}f} ± {c:.{digits}f}"


def _fewer(n_cell: int, n_seeds: int) -> str:
    """Say so when a cell stands on fewer seeds than its row (seeds without a success have no avg steps)."""
    return f" ({int(n_cell)} of {int(n_seeds)} seeds)" if 0 < int(n_cell) < int(n_seeds) else ""


def to_markdown(t: pd.DataFrame) -> str:
    lines = ["| method | budget | seeds | success % (ours, mean ± 95 % CI) | success % (paper) | avg steps (ours) "
             "| avg steps (paper) | low | medium | high |", "|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in t.iterrows():
        lines.append(
            f"| {r['method']} | {r['budget']} | {r['seeds']} | {_pm(r['success_pct'], r['success_ci95'])} | {_pm(r['paper_success_pct'], math.nan)} "
            f"| {_pm(r['avg_steps'], r['avg_steps_ci95'], 2)}{_fewer(r['avg_steps_seeds'], r['seeds'])} | {_pm(r['paper_avg_steps'], math.nan, 2)} | "
            + " | ".join(_pm(r[f"success_pct/{lv}"], r[f"success_ci95/{lv}"]) for lv in LEVELS) + " |"
        )
    return "\n".join(lines)


def write_formats(t: pd.DataFrame, out: Path, stem: str, markdown: str, tex_columns: list[str] | None = None) -> dict[str, Path]:
    """One table as <stem>.md (the given Markdown), <stem>.csv (every column) and <stem>.tex."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"md": out / f"{stem}.md", "csv": out / f"{stem}.csv", "tex": out / f"{stem}.tex"}
    paths["md"].write_text(markdown + "\n")
    t.to_csv(paths["csv"], index=False)
    tex = t[tex_columns] if tex_columns else t
    paths["tex"].write_text(tex.to_latex(index=False, float_format="%.2f", na_rep="--"))
    return paths


def write_table(t: pd.DataFrame, out: Path) -> dict[str, Path]:
    cols = ["method", "budget", "seeds", "success_pct", "success_ci95", "paper_success_pct", "avg_steps", "avg_steps_ci95",
            "avg_steps_seeds", "paper_avg_steps"]
    return write_formats(t, out, "table1", to_markdown(t), cols)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracking-uri", default=configured_tracking_uri(),
                    help="MLflow store (default: logger.tracking_uri of conf/logger/mlflow.yaml)")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--runs-csv", type=Path, nargs="+", default=None,
                    help="build from these exported runs.csv files instead of the store")
    ap.add_argument("--out", type=Path, default=Path("outputs/results"))
    args = ap.parse_args(argv)
    runs = runs_from_csv(args.runs_csv) if args.runs_csv else load_runs(args.tracking_uri, args.experiment)
    t = table_one(at_default_window(runs))
    write_table(t, args.out)
    print(to_markdown(t))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
