"""The learnability calibration table (docs/calibration.md) from its MLflow store.

    python -m prompted_explore.analysis.calibration --tracking-uri sqlite:///outputs/calibration/mlflow.db \
        --out experiments/results/archive/calibration

One row per calibration variant (``params.variant``, conf/calib/): seeds, final success (mean and
95 % CI over seeds, per occlusion level), the push share of the final evaluation's primitives, the
evaluation curve (mean over seeds at every eval step) and the steps to 0.5 / 0.7. Every variant in
the store is reported, the weak ones included. Written: calibration.{md,csv}, calibration_runs.csv
and calibration_curves.png.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.curves import steps_to_threshold, success_curves
from prompted_explore.analysis.table import LEVELS, _pm, load_runs, mean_ci


def _f(run: pd.Series, key: str) -> float:
    v = run.get(f"metrics.{key}")
    return float(v) if v is not None and not pd.isna(v) else float("nan")


def variant_rows(runs: pd.DataFrame, curves: pd.DataFrame) -> pd.DataFrame:
    """Per variant: the summary numbers of its seeds (the newest run of each seed counts)."""
    runs = runs.sort_values("start_time", ascending=False).drop_duplicates(["params.variant", "tags.seed"])
    reach = {t: steps_to_threshold(curves, t).set_index("run_id")["steps"] for t in (0.5, 0.7)}
    rows = []
    for variant, g in runs.groupby("params.variant"):
        g = g.sort_values("tags.seed")  # every per-seed list reads seed 0 first
        ids = g["run_id"].tolist()
        row = {"variant": variant, "method": g["tags.method"].iloc[0], "seeds": len(g)}
        per_seed = [_f(r, "final/success_rate") * 100 for _, r in g.iterrows()]
        row["success_pct"], row["success_ci95"], _ = mean_ci(per_seed)
        row["per_seed"] = ", ".join(f"{v:.0f}" for v in per_seed)
        for lv in LEVELS:
            row[f"success_pct/{lv}"], _, _ = mean_ci([_f(r, f"final/success_rate/{lv}") * 100 for _, r in g.iterrows()])
        pushes = sum(_f(r, "final/pushes") for _, r in g.iterrows())
        grasps = sum(_f(r, "final/grasps") for _, r in g.iterrows())
        row["push_share_pct"] = 100 * pushes / (pushes + grasps) if pushes + grasps > 0 else float("nan")
        for lv in LEVELS:  # the grasp-bias diagnosis: the mode mix where pushing is (not) needed
            p = sum(_f(r, f"final/pushes/{lv}") for _, r in g.iterrows())
            q = sum(_f(r, f"final/grasps/{lv}") for _, r in g.iterrows())
            row[f"push_share_pct/{lv}"] = 100 * p / (p + q) if p + q > 0 else float("nan")
        c = curves[curves["run_id"].isin(ids)].groupby("step")["value"].mean()
        row["curve"] = " ".join(f"{v:.2f}" for v in c.tolist())
        for t, s in reach.items():
            hit = [s.get(i, math.nan) for i in ids]
            row[f"steps_to_{t}"] = ", ".join("–" if pd.isna(h) else f"{int(h):,}" for h in hit)
        rows.append(row)
    return pd.DataFrame(rows).sort_values("variant", key=lambda v: v.map(_variant_number)).reset_index(drop=True)


def _variant_number(name: str) -> int:
    """c12_gamma09 -> 12, so rows read in the order the variants were designed."""
    digits = name[1:].split("_", 1)[0]
    return int(digits) if digits.isdigit() else 10**6


def to_markdown(t: pd.DataFrame) -> str:
    head = ("| variant | seeds | final success % (mean ± 95 % CI) | per seed | low | medium | high | push share % "
            "(low / med / high) | eval curve (mean over seeds) | steps to 0.5 | steps to 0.7 |")
    lines = [head, "|" + "---|" * 11]
    for _, r in t.iterrows():
        lv = " | ".join("–" if pd.isna(r[f"success_pct/{x}"]) else f"{r[f'success_pct/{x}']:.0f}" for x in LEVELS)
        shares = " / ".join(f"{r[f'push_share_pct/{x}']:.0f}" for x in LEVELS)
        lines.append(f"| {r['variant']} | {r['seeds']} | {_pm(r['success_pct'], r['success_ci95'])} | {r['per_seed']} | {lv} "
                     f"| {r['push_share_pct']:.0f} ({shares}) | {r['curve']} | {r['steps_to_0.5']} | {r['steps_to_0.7']} |")
    return "\n".join(lines)


def plot(curves: pd.DataFrame, runs: pd.DataFrame, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    variant_of = runs.set_index("run_id")["params.variant"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    c = curves.assign(variant=curves["run_id"].map(variant_of))
    for variant, g in c.groupby("variant"):
        m = g.groupby("step")["value"].mean()
        ax.plot(m.index, m.values, marker="o", label=variant)
    ax.axhline(0.7, color="grey", lw=0.8, ls="--")
    ax.set(xlabel="env steps", ylabel="eval success (mean over seeds)", ylim=(0, 1), title="Calibration (no LLM)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    path = out / "calibration_curves.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracking-uri", default="sqlite:///outputs/calibration/mlflow.db")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--out", type=Path, default=Path("experiments/results/archive/calibration"))
    args = ap.parse_args(argv)
    runs = load_runs(args.tracking_uri, args.experiment)
    if runs.empty or "params.variant" not in runs:
        raise SystemExit(f"no finished calibration runs in {args.tracking_uri}")
    runs = runs[runs["params.variant"].notna() & (runs["params.variant"] != "None")]
    curves = success_curves(args.tracking_uri, runs)
    t = variant_rows(runs, curves)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "calibration.md").write_text(to_markdown(t) + "\n")
    t.to_csv(args.out / "calibration.csv", index=False)
    keep = [c for c in runs.columns if c.startswith(("params.variant", "tags.method", "tags.seed", "tags.git_commit",
                                                     "metrics.final/", "run_id", "start_time", "end_time"))]
    runs[keep].to_csv(args.out / "calibration_runs.csv", index=False)
    plot(curves, runs, args.out)
    print(to_markdown(t))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
