"""The paper's guidance-window claim as paired tests, with the decision rule fixed before the data are in.

The claim (the paper's results): "a clear guidance-window effect—too short under-explores, too long delays
takeover—so a small early window yields the best trade-off". Per guide, the default
window T = 5,000 (A) is compared with the short one, T = 1,000, and the long one, T = 20,000 (B), paired by seed
(``stats.compare``: the seeds share scenes and initial networks), on the two primary metrics of the confirmation
(final success, sustained steps to 0.7 — a run that never sustains it is censored at the budget). Those four tests
are one Holm family per guide, tested in the claimed direction (T = 5,000 better). The answer per guide:

- **yes** — at least one short test *and* at least one long test confirmed;
- **partly (short)** / **partly (long)** — only one side confirmed;
- **no** — none confirmed: the seeds did not resolve the claim (no evidence of no effect either);
- **not tested** — a needed window has fewer than two seeds in common with T = 5,000.

Until both the short and the long window have every planned seed in common with T = 5,000, the answer is marked
**interim (n of N planned seeds)**: the rule is the same, but a later seed can change it either way (added on
2026-12-18 after 5 of the heuristic guide's 20 window runs, whose two-seed answer read as final).

Every other window (0, 2,500, 10,000) against 5,000, and the area under the evaluation curve, is reported
beside them, untested (``p_holm`` empty). The rule was written on 2026-12-18 after 3 of the heuristic guide's 20
window runs and none of the LLM's (experiments/results/window/README.md says which).
"""

from __future__ import annotations

import pandas as pd

from prompted_explore.analysis.stats import PRIMARY_METRICS, comparisons

DEFAULT, SHORT, LONG = 5000, 1000, 20000
UNGUIDED = "sac_shaping"  # every guide's T = 0


def label(guide: str, t_guide: int) -> str:
    return f"{guide}@T{t_guide}"


def window_runs(runs: pd.DataFrame, guide: str, unguided: str = UNGUIDED) -> pd.DataFrame:
    """The guide's runs and the unguided ones, each relabelled ``<guide>@T<window>`` (unguided: T = 0), so that
    ``stats.comparisons`` compares windows as it compares methods."""
    rows = runs[runs["tags.method"].isin([guide, unguided])].copy()
    t = pd.to_numeric(rows.get("params.guidance.t_guide"), errors="coerce").fillna(0).astype(int)
    t = t.where(rows["tags.method"] != unguided, 0)
    rows["tags.method"] = [label(guide, int(w)) for w in t]
    return rows


def _seeds(runs: pd.DataFrame, method: str) -> set[int]:
    return set(runs.loc[runs["tags.method"] == method, "tags.seed"].astype(int))


def guide_tests(runs: pd.DataFrame, guide: str, censor_at: float, reps: int,
                planned: int | None = None) -> tuple[pd.DataFrame, str]:
    """One guide's window comparisons (``stats.comparisons`` rows plus ``guide``) and its answer; with ``planned``
    (the seeds the sweep plans per window) an answer from fewer common seeds is marked interim."""
    rows = window_runs(runs, guide)
    ref = label(guide, DEFAULT)
    windows = sorted({int(m.rsplit("@T", 1)[1]) for m in rows["tags.method"]} - {DEFAULT})
    common = {t: len(_seeds(rows, ref) & _seeds(rows, label(guide, t))) for t in windows}
    pairs = [(ref, label(guide, t)) for t in windows if common[t] >= 2]
    family = [p for p in pairs if p[1] in (label(guide, SHORT), label(guide, LONG))]
    if not pairs:
        return pd.DataFrame(), "not tested"
    df = comparisons(rows, pairs, censor_at, reps, family=family, claimed=family).assign(guide=guide)
    n = min(common.get(SHORT, 0), common.get(LONG, 0))
    interim = planned is not None and n < planned
    return df, answer(df, guide) + (f" (interim: {n} of {planned} planned seeds)" if interim else "")


def answer(df: pd.DataFrame, guide: str) -> str:
    """The decision rule of the module docstring, from one guide's comparison rows."""
    def side(t: int) -> bool | None:
        tested = df[(df["b"] == label(guide, t)) & df["metric"].isin(PRIMARY_METRICS)]
        return None if tested.empty else bool((tested["verdict"] == "confirmed").any())

    short, long = side(SHORT), side(LONG)
    if short is None or long is None:
        return "not tested" if short is None and long is None else \
            f"not tested ({'short' if short is None else 'long'} window missing)"
    return {(True, True): "yes", (True, False): "partly (short)", (False, True): "partly (long)",
            (False, False): "no"}[(short, long)]


def window_tests(runs: pd.DataFrame, guides: list[str], censor_at: float = 30_000, reps: int = 20_000,
                 planned: dict[str, int] | None = None) -> tuple[pd.DataFrame, dict[str, str]]:
    """Every guide's window comparisons, one frame, and the answer per guide (``planned``: seeds per guide)."""
    frames, answers = [], {}
    for guide in guides:
        df, answers[guide] = guide_tests(runs, guide, censor_at, reps, (planned or {}).get(guide))
        frames.append(df)
    frames = [f for f in frames if not f.empty]
    return (pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()), answers


def tests_markdown(df: pd.DataFrame, answers: dict[str, str]) -> str:
    """The answers, then the comparison table (A = T 5,000 throughout)."""
    from prompted_explore.analysis.stats import to_markdown

    lines = ["The paper's window claim, per guide (rule: `analysis/window_claims.py`): "
             + "; ".join(f"**{g}: {a}**" for g, a in answers.items()), ""]
    return "\n".join(lines + ([to_markdown(df)] if not df.empty else ["No window has two seeds in common with T = 5,000."]))
