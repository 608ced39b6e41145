"""Learning curves from the MLflow store: the time-to-success figure (the paper's Fig. 3) and the
guidance-window figure (final success and time-to-0.7 against T_guide).

Both read the periodic deterministic evaluation (``eval/success_rate``, LLM off, unshaped reward)
of finished runs; steps are env steps of the whole method (the gate's SAC phase included).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from prompted_explore.analysis.table import TABLE_I, _pm, mean_ci

EVAL_KEY = "eval/success_rate"


def success_curves(tracking_uri: str, runs: pd.DataFrame, key: str = EVAL_KEY) -> pd.DataFrame:
    """One row per (run, eval step): run_id, method, seed, t_guide, step, value. ``tracking_uri``: a store or
    run records (``tracking.run_records.source_history``)."""
    from prompted_explore.tracking.run_records import source_history

    history = source_history(tracking_uri)
    rows = []
    for _, r in runs.iterrows():
        for step, value in history(r["run_id"], key):
            rows.append({"run_id": r["run_id"], "method": r["tags.method"], "seed": r.get("tags.seed"),
                         "t_guide": _t_guide(r), "step": step, "value": value})
    cols = ["run_id", "method", "seed", "t_guide", "step", "value"]
    return pd.DataFrame(rows, columns=cols).sort_values(["run_id", "step"]).reset_index(drop=True)


def _t_guide(row) -> int:
    v = row.get("params.guidance.t_guide")
    try:
        return int(float(v))
    except (TypeError, ValueError):
        return 0


def curve_summary(curves: pd.DataFrame, confidence: float = 0.95) -> pd.DataFrame:
    """Per method and eval step: mean success, the Student-t half-width over seeds, and n."""
    rows = []
    for (method, step), g in curves.groupby(["method", "step"]):
        m, h, n = mean_ci(g["value"].tolist(), confidence)
        rows.append({"method": method, "step": step, "mean": m, "ci95": h, "n": n})
    return pd.DataFrame(rows, columns=["method", "step", "mean", "ci95", "n"])


def steps_to_threshold(curves: pd.DataFrame, threshold: float = 0.7) -> pd.DataFrame:
    """Per run: the first eval step with success >= threshold (NaN where it never got there)."""
    rows = []
    for run_id, g in curves.groupby("run_id"):
        hit = g[g["value"] >= threshold]
        rows.append({"run_id": run_id, "method": g["method"].iloc[0], "t_guide": g["t_guide"].iloc[0],
                     "steps": float(hit["step"].min()) if len(hit) else float("nan")})
    return pd.DataFrame(rows, columns=["run_id", "method", "t_guide", "steps"])


SUSTAIN = 3  # evaluations a sustained crossing averages


def sustained_steps_to_threshold(curves: pd.DataFrame, threshold: float = 0.7, window: int = SUSTAIN) -> pd.DataFrame:
    """Per run: the first eval step from which that evaluation and the next ``window - 1`` average
    ``>= threshold`` (NaN where none does). One evaluation of 30 episodes has a standard error of
    sqrt(p (1 - p) / 30) ~ 0.084 at p = 0.7, so a single lucky one can cross 0.7 from a true 0.55; the
    average of three (~0.048) rarely does. With the paper profile's dense early evaluations (every 250
    steps to 5,000) three evaluations span 500 steps early and 2,000 later."""
    rows = []
    for run_id, g in curves.groupby("run_id"):
        g = g.sort_values("step")
        v, s = g["value"].to_numpy(dtype=float), g["step"].to_numpy()
        hit = next((float(s[i]) for i in range(len(v) - window + 1) if v[i : i + window].mean() >= threshold),
                   float("nan"))
        rows.append({"run_id": run_id, "method": g["method"].iloc[0], "t_guide": g["t_guide"].iloc[0], "steps": hit})
    return pd.DataFrame(rows, columns=["run_id", "method", "t_guide", "steps"])


def area_under_curve(curves: pd.DataFrame) -> pd.DataFrame:
    """Per run: the area under the evaluation curve (trapezoids over env steps) divided by the span it
    covers, i.e. the mean success over training, in [0, 1]; NaN with fewer than two evaluations."""
    rows = []
    for run_id, g in curves.groupby("run_id"):
        g = g.sort_values("step")
        v, s = g["value"].to_numpy(dtype=float), g["step"].to_numpy(dtype=float)
        auc = float(np.trapezoid(v, s) / (s[-1] - s[0])) if len(s) >= 2 and s[-1] > s[0] else float("nan")
        rows.append({"run_id": run_id, "method": g["method"].iloc[0], "t_guide": g["t_guide"].iloc[0], "auc": auc})
    return pd.DataFrame(rows, columns=["run_id", "method", "t_guide", "auc"])


def _reach_label(per_run: pd.DataFrame) -> str:
    """The legend's steps to the threshold over every run, reached or not: the median (a run that never holds it
    counts as later than any that does, so a median exists only where most runs reach it) and how many reached it.
    A mean over the runs that reached it would describe the lucky ones only (2 of 5: "19,500 ± 69,884")."""
    steps = per_run["steps"].to_numpy(dtype=float)
    n, k = len(steps), int(np.isfinite(steps).sum())
    if k == 0:
        return f"never reached (0/{n} runs)"
    ordered = np.sort(np.where(np.isfinite(steps), steps, np.inf))
    median = ordered[(n - 1) // 2] if n % 2 else (ordered[n // 2 - 1] + ordered[n // 2]) / 2
    text = f"median {median:,.0f} steps" if np.isfinite(median) else "median not reached"
    return f"{text} ({k}/{n} runs reached it)"


def plot_time_to_success(curves: pd.DataFrame, out: Path, threshold: float = 0.7,
                         methods: dict = TABLE_I, title: str | None = None, starts: dict[str, float] | None = None,
                         references: dict[str, float] | None = None, stem: str = "time_to_success") -> dict[str, Path]:
    """Fig. 3: success against training steps per method, mean with a 95 % band, the threshold line, the
    sustained steps-to-threshold per run (three evaluations averaging it: one lucky 30-episode evaluation cannot set
    it; the median over every run and how many reached it) in the legend, and a marker where the *mean curve* first reaches it.

    ``starts``: a method drawn only from that step (the PPO gate from its fork: before it, its run *is* the
    LLM row's SAC phase, and drawing it there hides that row). ``references``: label -> success rate of a
    policy that does not learn (the heuristic and random policies), each drawn as a horizontal line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summary = curve_summary(curves)
    reach = sustained_steps_to_threshold(curves, threshold)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    crossings = 0  # threshold labels drawn so far: each next one sits lower, so neighbours do not overprint
    for method, label in methods.items():
        s = summary[summary["method"] == method].sort_values("step")
        start = (starts or {}).get(method)
        s = s if start is None else s[s["step"] >= start]
        if s.empty:
            continue
        n = int(s["n"].max())
        per_run = reach[reach["method"] == method]
        fork = "" if start is None else f", from its fork at {start:,.0f}"
        line, = ax.plot(s["step"], s["mean"], marker="o", ms=3,
                        label=f"{label} (n={n}{fork}); sustained {threshold:g}: {_reach_label(per_run)}")
        band = s["ci95"].fillna(0.0)
        ax.fill_between(s["step"], (s["mean"] - band).clip(0, 1), (s["mean"] + band).clip(0, 1),
                        color=line.get_color(), alpha=0.2, lw=0)
        crossed = s[s["mean"] >= threshold]
        if len(crossed):  # where the mean curve first reaches the threshold
            x = float(crossed["step"].iloc[0])
            ax.axvline(x, color=line.get_color(), ls=":", lw=1)
            ax.annotate(f"{x:,.0f}", (x, threshold), textcoords="offset points", xytext=(3, -12 - 10 * crossings),
                        color=line.get_color(), fontsize=8)
            crossings += 1
    for (label, value), style in zip((references or {}).items(), ("-.", (0, (1, 3)), "--"), strict=False):
        ax.axhline(value, color="black", ls=style, lw=1, label=f"{label}: {value:.3f}")
    ax.axhline(threshold, color="grey", ls="--", lw=1)
    ax.set_xlabel("training env steps")
    ax.set_ylabel("eval success rate (deterministic, LLM off)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(title or "Time to success")
    # below the axes: inside, five or more entries cover the early curves the figure is about (saved with bbox tight)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.14), borderaxespad=0.0)
    ax.grid(alpha=0.3)
    return _save(fig, Path(out), stem)


GUIDE_LABELS = {"llm_sac_shaping": "LLM", "geometry_sac_shaping": "LLM, no ready answers",
                "heuristic_sac_shaping": "heuristic", "random_sac_shaping": "random"}


def window_summary(runs: pd.DataFrame, curves: pd.DataFrame, threshold: float = 0.7,
                   guides: tuple[str, ...] = ("llm_sac_shaping",), unguided: str = "sac_shaping") -> pd.DataFrame:
    """Per guide and T_guide (the unguided SAC + shaping runs are every guide's T_guide = 0): final success,
    the first step at ``threshold`` and the sustained one (three evaluations averaging it), and the AUC.

    The sustained steps come twice: mean ± t-CI over the runs that hold the threshold (as before), and a summary that
    counts every run, one that never holds it censored at its budget (``params.budget.total_steps``, else the last
    evaluation step): the upper median (an observed value, never an average of a step and the censored budget) and
    the min-max range. A t-interval over two runs that hold it reaches below zero steps; the censored summary cannot."""
    runs = runs[runs["tags.method"].isin([*guides, unguided])].copy()
    runs["t_guide"] = [0 if r["tags.method"] == unguided else _t_guide(r) for _, r in runs.iterrows()]
    mine = curves[curves["run_id"].isin(runs["run_id"])]
    first = steps_to_threshold(mine, threshold).set_index("run_id")["steps"]
    sustained = sustained_steps_to_threshold(mine, threshold).set_index("run_id")["steps"]
    auc = area_under_curve(mine).set_index("run_id")["auc"]
    key = f"steps_to_{threshold:g}"
    rows = []
    for guide in guides:
        of_guide = runs[runs["tags.method"].isin([guide, unguided])]
        for t, g in of_guide.groupby("t_guide"):
            s, sh, n = mean_ci((g["metrics.final/success_rate"] * 100).tolist())
            reached, held = first.reindex(g["run_id"]).dropna(), sustained.reindex(g["run_id"]).dropna()
            tm, th, _ = mean_ci(reached.tolist())
            hm, hh, _ = mean_ci(held.tolist())
            am, ah, _ = mean_ci(auc.reindex(g["run_id"]).dropna().tolist())
            censored = _censored_summary(sustained.reindex(g["run_id"]), _budget(g, mine))
            rows.append({**{f"sustained_{key}_{k}": v for k, v in censored.items()},"guide": GUIDE_LABELS.get(guide, guide), "t_guide": int(t), "seeds": n, "success_pct": s,
                         "success_ci95": sh, key: tm, f"{key}_ci95": th, "reached": int(len(reached)),
                         f"sustained_{key}": hm, f"sustained_{key}_ci95": hh, "sustained_reached": int(len(held)),
                         "auc": am, "auc_ci95": ah})
    cols = ["guide", "t_guide", "seeds", "success_pct", "success_ci95", key, f"{key}_ci95", "reached",
            f"sustained_{key}", f"sustained_{key}_ci95", "sustained_reached", "auc", "auc_ci95",
            *(f"sustained_{key}_{k}" for k in ("median", "min", "max", "budget"))]
    return pd.DataFrame(rows, columns=cols).sort_values(["guide", "t_guide"]).reset_index(drop=True)


def _budget(group: pd.DataFrame, curves: pd.DataFrame) -> float:
    """The steps a run that never sustains the threshold is censored at: the runs' budget, else their last evaluation."""
    if "params.budget.total_steps" in group:
        steps = pd.to_numeric(group["params.budget.total_steps"], errors="coerce").dropna()
        if len(steps):
            return float(steps.max())
    return float(curves.loc[curves["run_id"].isin(group["run_id"]), "step"].max())


def _censored_summary(steps: pd.Series, budget: float) -> dict[str, float]:
    """Upper median, min and max of per-run steps with the runs that never got there (NaN) counted at the budget;
    the median is the budget itself where half the runs or more never got there (reported as "never")."""
    values = np.sort(steps.fillna(budget).to_numpy(dtype=float))
    if not len(values):
        return {"median": float("nan"), "min": float("nan"), "max": float("nan"), "budget": budget}
    return {"median": float(values[len(values) // 2]), "min": float(values[0]), "max": float(values[-1]),
            "budget": budget}


def window_markdown(summary: pd.DataFrame, threshold: float = 0.7) -> str:
    key = f"steps_to_{threshold:g}"
    lines = [f"| guide | T_guide | seeds | final success % (mean ± 95 % CI) | steps to {threshold:g}, first (runs "
             f"reaching it) | steps to {threshold:g}, sustained (runs) | sustained, every run: upper median "
             f"(min–max; never = censored at the budget) | AUC |", "|---|---|---|---|---|---|---|---|"]
    for _, r in summary.iterrows():
        n = int(r["seeds"])
        first = "never" if math.isnan(r[key]) else _pm(r[key], r[key + "_ci95"], 0)
        held = "never" if math.isnan(r["sustained_" + key]) else _pm(r["sustained_" + key], r[f"sustained_{key}_ci95"], 0)
        auc = "–" if math.isnan(r["auc"]) else _pm(r["auc"], r["auc_ci95"], 3)
        lines.append(f"| {r['guide']} | {int(r['t_guide'])} | {n} | {_pm(r['success_pct'], r['success_ci95'])} | "
                     f"{first} ({int(r['reached'])}/{n}) | {held} ({int(r['sustained_reached'])}/{n}) | "
                     f"{_censored_text(r, 'sustained_' + key)} | {auc} |")
    return "\n".join(lines)


def _censored_text(row: pd.Series, prefix: str) -> str:
    """ "median (min–max)", each value at the budget written "never"."""
    budget = row[f"{prefix}_budget"]

    def one(v: float) -> str:
        return "–" if math.isnan(v) else "never" if v >= budget else f"{v:,.0f}"

    low, high = one(row[f"{prefix}_min"]), one(row[f"{prefix}_max"])
    return one(row[f"{prefix}_median"]) + ("" if low == high else f" ({low}–{high})")


def plot_guidance_window(summary: pd.DataFrame, out: Path, threshold: float = 0.7,
                         title: str | None = None) -> dict[str, Path]:
    """Per guide, against T_guide: final success (left, mean and t-CI) and the sustained steps to the threshold
    (right: every run, a run that never held it censored at the budget; upper median, bars min to max; k/n of the
    runs that held it annotated; the dashed line is the budget, "never")."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(8.6, 3.6))
    key = f"sustained_steps_to_{threshold:g}"
    for guide, g in summary.groupby("guide", sort=False):
        x = g["t_guide"].to_numpy()
        a.errorbar(x, g["success_pct"], yerr=g["success_ci95"].fillna(0), marker="o", capsize=3, label=guide)
        med = g[f"{key}_median"].to_numpy(dtype=float)
        span = np.vstack([med - g[f"{key}_min"].to_numpy(dtype=float), g[f"{key}_max"].to_numpy(dtype=float) - med])
        b.errorbar(x, med, yerr=np.nan_to_num(span), marker="o", capsize=3, label=guide)
        for xi, yi, k, n in zip(x, med, g["sustained_reached"], g["seeds"]):
            b.annotate(f"{k}/{n}", (xi, 0 if np.isnan(yi) else yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
    budget = summary[f"{key}_budget"].max()
    if not np.isnan(budget):
        b.axhline(budget, ls="--", lw=0.8, color="grey")
        b.annotate("never (censored at the budget)", (0, budget), textcoords="offset points", xytext=(2, -10),
                   fontsize=7, color="grey")
        b.set_ylim(0, budget * 1.08)
    a.set_ylabel("final success % (mean, 95 % CI)")
    a.set_ylim(-2, 102)
    b.set_ylabel(f"sustained steps to {threshold:g}\n(upper median, min–max over runs)")
    for ax in (a, b):
        ax.set_xlabel("T_guide (env steps)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(title or "Guidance window (T_guide = 0: SAC + shaping, no guide)", fontsize=10)
    fig.tight_layout()
    return _save(fig, Path(out), "guidance_window")


def _save(fig, out: Path, stem: str) -> dict[str, Path]:
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    paths = {"png": out / f"{stem}.png", "pdf": out / f"{stem}.pdf"}
    fig.savefig(paths["png"], dpi=150, bbox_inches="tight")
    fig.savefig(paths["pdf"], bbox_inches="tight")
    plt.close(fig)
    return paths
