"""Read a guide's expected paper-scale result off the guide-quality curve, from its offline score alone.

Why: a user scores their own LLM with ``make eval-proposer`` (minutes, no training) and wants to know, before a
paper-scale run, what guiding with it would buy. The committed curve (``guide_quality/curve/guide_quality.csv``:
SAC + shaping guided by the mixture at q = 0 … 1, five seeds each, and unguided on the same seeds) maps an offline
progress share to final success by linear interpolation between the two mixture points around it — the reading
``analysis/guide_quality.placement`` applies to the project's own guides. A guide that is never valid is read as
unguided instead: an invalid answer falls back to SAC's own action (``guidance/mixer.py``), while the curve's
q = 0 end executes valid random primitives, which do harm.

    python -m prompted_explore.analysis.place_guide outputs/eval_proposer/summary.csv   # make eval-proposer runs it
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd

from prompted_explore.analysis.guide_quality import RESULTS, UNGUIDED_LABEL

CURVE = RESULTS / "guide_quality" / "curve" / "guide_quality.csv"


def read_off(curve: pd.DataFrame, progress_pct: float, valid_pct: float) -> dict:
    """The curve's reading at one guide's offline shares: the mixture's q of that progress share, the expected
    final success (a fraction) and its gain over the curve's unguided runs, and a note where the reading is
    not the interpolation (outside the measured range, or a guide with no valid answer)."""
    mix = curve[curve["q"].notna()].sort_values("progress_pct")
    unguided = float(curve.loc[curve["guide"] == UNGUIDED_LABEL, "final success"].iloc[0])
    if len(mix) < 2 or math.isnan(progress_pct):
        raise ValueError("the curve needs two mixture points and the guide a progress share")
    if valid_pct == 0:
        return {"q": math.nan, "final": unguided, "gain": 0.0,
                "note": "no valid answer: every guided step falls back to SAC's own action, i.e. unguided"}
    xs = mix["progress_pct"].to_numpy(dtype=float)
    final = float(np.interp(progress_pct, xs, mix["final success"].to_numpy(dtype=float)))
    inside = xs.min() <= progress_pct <= xs.max()
    return {"q": float(np.interp(progress_pct, xs, mix["q"].to_numpy(dtype=float))), "final": final,
            "gain": final - unguided, "note": "" if inside else "outside the curve's range: read at its end"}


def placements(summary: pd.DataFrame, curve: pd.DataFrame) -> pd.DataFrame:
    """Every proposer of an ``eval_proposer`` summary.csv read off the curve."""
    rows = []
    for _, r in summary.iterrows():
        rows.append({"proposer": r["proposer"], "decisions": int(r["n"]), "valid_pct": float(r["valid_pct"]),
                     "progress_pct": float(r["progress_pct"]),
                     **read_off(curve, float(r["progress_pct"]), float(r["valid_pct"]))})
    return pd.DataFrame(rows)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary", type=Path, help="an eval_proposer summary.csv (make eval-proposer: outputs/eval_proposer/)")
    ap.add_argument("--curve", type=Path, default=CURVE, help="the curve's table (default: the committed one)")
    args = ap.parse_args(argv)
    for path in (args.summary, args.curve):
        if not path.exists():
            raise SystemExit(f"{path}: not found (score a guide first: make eval-proposer PROPOSER=...)")
    curve, summary = pd.read_csv(args.curve), pd.read_csv(args.summary)
    lacking = [c for c in ("proposer", "n", "valid_pct", "progress_pct") if c not in summary.columns]
    if lacking:
        raise SystemExit(f"{args.summary}: not an eval_proposer summary.csv (lacks {', '.join(lacking)})")
    base = float(curve.loc[curve["guide"] == UNGUIDED_LABEL, "final success"].iloc[0])
    print(f"read off {args.curve.name} (SAC + shaping, 30,000 steps, T_guide 5,000; unguided {base:.1%}):")
    unscored = summary[summary[["progress_pct", "valid_pct"]].isna().any(axis=1)]["proposer"].tolist()
    if unscored:
        print(f"  not placed (no scored decision): {', '.join(map(str, unscored))}")
    for _, p in placements(summary.dropna(subset=["progress_pct", "valid_pct"]), curve).iterrows():
        q = "–" if math.isnan(p["q"]) else f"{p['q']:.2f}"
        print(f"  {p['proposer']}: valid {p['valid_pct']:.1f} %, progress {p['progress_pct']:.1f} % of {p['decisions']}"
              f" -> as the mixture at q {q}: expected final success {p['final']:.1%}, {p['gain'] * 100:+.1f} points"
              f" over unguided{'  (' + p['note'] + ')' if p['note'] else ''}")


if __name__ == "__main__":
    main()
