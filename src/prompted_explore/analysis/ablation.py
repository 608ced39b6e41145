"""The proposer ablation the paper lacks: is it the LLM, or any structured prior (the geometric
heuristic, a random valid primitive)? And is it the shaping (the sparse rows)? Same budget, same
guidance window, same learner; only the proposer and/or the shaping differ.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.curves import steps_to_threshold, sustained_steps_to_threshold
from prompted_explore.analysis.table import _pm, mean_ci, write_formats

# method -> (proposer, shaping) as the rows read
ABLATION = {
    "llm_sac_shaping": ("LLM", "push-first"),
    "geometry_sac_shaping": ("LLM, no ready answers (geometry prompt)", "push-first"),
    "heuristic_sac_shaping": ("geometric heuristic", "push-first"),
    "random_sac_shaping": ("random valid primitive", "push-first"),
    "sac_shaping": ("none", "push-first"),
    "llm_sac_sparse": ("LLM", "none (sparse)"),
    "sac_sparse": ("none", "none (sparse)"),
}


def ablation_table(runs: pd.DataFrame, curves: pd.DataFrame, threshold: float = 0.7,
                   methods: dict = ABLATION) -> pd.DataFrame:
    reach = steps_to_threshold(curves, threshold).set_index("run_id") if len(curves) else None
    held = sustained_steps_to_threshold(curves, threshold).set_index("run_id") if len(curves) else None
    rows = []
    for method, (proposer, shaping) in methods.items():
        g = runs[runs["tags.method"] == method] if len(runs) else runs
        s, sh, n = mean_ci((g["metrics.final/success_rate"] * 100).tolist() if len(g) else [])
        a, ah, _ = mean_ci(g["metrics.final/avg_steps"].tolist() if len(g) and "metrics.final/avg_steps" in g else [])
        llm, _, _ = mean_ci(g["metrics.final/llm_actions"].tolist() if len(g) and "metrics.final/llm_actions" in g else [])
        model = ""
        if proposer.startswith("LLM") and len(g) and "params.proposer.model" in g:
            model = f" ({', '.join(sorted(set(g['params.proposer.model'].dropna())))})"
        steps = reach.reindex(g["run_id"])["steps"].dropna() if reach is not None and len(g) else pd.Series(dtype=float)
        tm, th, _ = mean_ci(steps.tolist())
        kept = held.reindex(g["run_id"])["steps"].dropna() if held is not None and len(g) else pd.Series(dtype=float)
        km, kh, _ = mean_ci(kept.tolist())
        rows.append({"method": method, "proposer": proposer + model, "shaping": shaping, "seeds": n,
                     "success_pct": s, "success_ci95": sh, "avg_steps": a, "avg_steps_ci95": ah,
                     f"steps_to_{threshold:g}": tm, f"steps_to_{threshold:g}_ci95": th, "reached": int(len(steps)),
                     f"sustained_steps_to_{threshold:g}": km, f"sustained_steps_to_{threshold:g}_ci95": kh,
                     "sustained_reached": int(len(kept)), "llm_actions": llm})
    return pd.DataFrame(rows)


def _steps(r: pd.Series, key: str, reached: str, n: int) -> str:
    return "–" if math.isnan(r[key]) else f"{_pm(r[key], r[key + '_ci95'], 0)} ({int(r[reached])}/{n})"


def to_markdown(t: pd.DataFrame, threshold: float = 0.7) -> str:
    """The first crossing (one evaluation at the threshold) beside the sustained one (three evaluations averaging it,
    which one lucky 30-episode evaluation cannot set): the comparisons use the sustained one."""
    key = f"steps_to_{threshold:g}"
    lines = [f"| method | proposer | shaping | seeds | success % (mean ± 95 % CI) | avg steps | steps to {threshold:g}, "
             f"first evaluation (runs reaching it) | sustained steps to {threshold:g} (runs holding it) | "
             "proposals executed |", "|---|---|---|---|---|---|---|---|---|"]
    for _, r in t.iterrows():
        n = int(r["seeds"])
        llm = "–" if math.isnan(r["llm_actions"]) else f"{r['llm_actions']:.0f}"
        lines.append(f"| {r['method']} | {r['proposer']} | {r['shaping']} | {n} | "
                     f"{_pm(r['success_pct'], r['success_ci95'])} | {_pm(r['avg_steps'], r['avg_steps_ci95'], 2)} | "
                     f"{_steps(r, key, 'reached', n)} | {_steps(r, 'sustained_' + key, 'sustained_reached', n)} | "
                     f"{llm} |")
    return "\n".join(lines)


def write_ablation(t: pd.DataFrame, out: Path) -> dict[str, Path]:
    return write_formats(t, out, "ablation", to_markdown(t))
