"""How good must a guide be before guiding pays? The dose-response curve of issue 46, by its registered protocol
(experiments/protocols/guide_quality.md, committed before its runs).

The guide of controlled quality is the mixture (``proposer=mixture``: the heuristic's primitive with probability q,
else the random guide's draw); each q's quality is also measured offline as a *progress share* (the share of a
fixed decision set where the proposal, executed in the simulator, lifts the target, frees it or lowers its
occlusion: ``experiments/eval_proposer.py --scenes decisions``). The curve is SAC + shaping's final success,
sustained steps to 0.7 and area under the curve against q and against that share, each q paired by seed with
unguided SAC + shaping. The protocol's tests:

- **T1** (guiding pays at q): mixture(q) − unguided on final success, paired t, one-sided (greater), the five
  p-values Holm-adjusted at 0.05; the smallest q whose T1 rejects is *the smallest quality at which guiding pays*.
  The same on sustained steps to 0.7 (lower is better), reported, not claimed.
- **T2** (matching the heuristic guide): mixture(q) − mixture(1) on final success for q < 1, two-sided paired t;
  q *matches* when the difference's 95 % interval contains 0 and its mean is above −3 points.

An answer from fewer seeds than the protocol plans is marked interim. The project's LLM guides are then placed on
the curve by their own progress share (linear interpolation between the two mixture points around it) and their
measured paper-scale results shown beside the prediction — measured on other seeds and another evaluation set
(Table I's), so the placement is exploratory. The heuristic, random and unguided runs of Table I's seeds are shown
the same way: where the curve's end points and Table I's differ, that is the shift between the two seed sets.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from prompted_explore.analysis.stats import METRICS, compare, holm, iqm_interval
from prompted_explore.analysis.table import mean_ci
from prompted_explore.core.project import ROOT

GUIDE, UNGUIDED = "mixture_sac_shaping", "sac_shaping"
UNGUIDED_LABEL = "unguided"
ALPHA, MATCH_MARGIN = 0.05, 0.03  # T1's family-wise level; T2's "above -3 points"
RESULTS = ROOT / "experiments" / "results"
OFFLINE = (RESULTS / "guide_quality" / "offline" / "summary.csv",
           RESULTS / "guide_quality" / "offline_no_candidates" / "summary.csv")
# The guides placed on the curve: offline proposer name -> (Table I method, what it is). The no-candidate LLM was
# never run at paper scale (0 of 30 answers usable: llm_without_candidates/no_candidates).
PLACED = {
    "embedded": ("llm_sac_shaping", "LLM, compact prompt (Table I's guide)"),
    "embedded_geometry": ("geometry_sac_shaping", "LLM, geometry prompt"),
    "embedded_no_candidates": (None, "LLM, no candidates"),
    "heuristic": ("heuristic_sac_shaping", "heuristic guide (= q 1)"),
    "random": ("random_sac_shaping", "random guide (= q 0)"),
}
OBSERVED = RESULTS / "table1" / "runs.csv"  # Table I's seeds 0-4, tuned evaluation set


def quality_label(q) -> str:
    return f"q={float(q):g}"


def quality_runs(runs: pd.DataFrame) -> pd.DataFrame:
    """The mixture's runs relabelled ``q=<q>`` (``tags.method``) with their ``q``, and the unguided ones as
    ``unguided`` (q NaN): ``stats.compare`` then compares qualities as it compares methods."""
    rows = runs[runs["tags.method"].isin([GUIDE, UNGUIDED])].copy()
    if (rows["tags.method"] == GUIDE).any() and "params.proposer.q" not in rows:
        raise ValueError(f"{GUIDE} runs without params.proposer.q: their quality is unknown")
    q = pd.to_numeric(rows.get("params.proposer.q", pd.Series(np.nan, index=rows.index)), errors="coerce")
    rows["q"] = q.where(rows["tags.method"] == GUIDE)
    rows["tags.method"] = [UNGUIDED_LABEL if m == UNGUIDED else quality_label(v)
                           for m, v in zip(rows["tags.method"], rows["q"])]
    return rows


def offline_shares(paths=OFFLINE) -> pd.DataFrame:
    """Every guide's offline scores (proposer, n, valid_pct, progress_pct, worse_pct) from the benchmark's
    summary.csv files; a mixture's proposer name is ``mixture@<q>``."""
    frames = [pd.read_csv(p) for p in paths if Path(p).exists()]
    if not frames:
        return pd.DataFrame(columns=["proposer", "n", "valid_pct", "progress_pct", "worse_pct"])
    df = pd.concat(frames, ignore_index=True)
    df["proposer"] = df["proposer"].str.replace(r"\s*\[.*\]$", "", regex=True)
    return df[["proposer", "n", "valid_pct", "progress_pct", "worse_pct"]].drop_duplicates("proposer")


def _progress_of(offline: pd.DataFrame, label: str) -> float:
    name = "mixture@" + label.split("=", 1)[1] if label.startswith("q=") else None
    row = offline[offline["proposer"] == name]
    return float(row["progress_pct"].iloc[0]) if len(row) else math.nan


def _labels(rows: pd.DataFrame) -> list[str]:
    qs = sorted({float(v) for v in rows["q"].dropna()})
    return ([UNGUIDED_LABEL] if (rows["tags.method"] == UNGUIDED_LABEL).any() else []) + [quality_label(q) for q in qs]


def curve_table(rows: pd.DataFrame, offline: pd.DataFrame, budget: float, reps: int) -> pd.DataFrame:
    """One row a quality (unguided first): its seeds, progress share, and each outcome's mean, 95 % t-interval
    half-width and IQM with its stratified-bootstrap interval; sustained steps censored at ``budget``."""
    out = []
    for label in _labels(rows):
        g = rows[rows["tags.method"] == label].sort_values("tags.seed")
        rec = {"guide": label, "q": g["q"].iloc[0], "n": len(g), "seeds": " ".join(g["tags.seed"].astype(str)),
               "progress_pct": _progress_of(offline, label)}
        for metric, (col, higher) in METRICS.items():
            x = pd.to_numeric(g[col], errors="coerce")
            x = (x if higher else x.fillna(budget)).to_numpy(dtype=float)
            mean, half, _ = mean_ci(x)
            iqm = iqm_interval(x, reps) if len(x) else (math.nan,) * 3
            rec.update({f"{metric}": mean, f"{metric} ci95": half, f"{metric} iqm": iqm[0],
                        f"{metric} iqm_lo": iqm[1], f"{metric} iqm_hi": iqm[2]})
        out.append(rec)
    return pd.DataFrame(out)


def _one_sided(c, higher: bool) -> float:
    """The paired t's one-sided p for "guided better" from its two-sided p."""
    better = c.diff > 0 if higher else c.diff < 0  # Comparison.diff: steps stay A - B
    if c.diff == 0:
        return 1.0 if c.p_value >= 1.0 else 0.5
    return c.p_value / 2 if better else 1 - c.p_value / 2


TEST_COLUMNS = ["test", "a", "b", "metric", "n", "seeds", "mean_a", "mean_b", "diff", "diff_ci95", "p_two_sided",
                "p_one_sided", "a_better_seeds", "p_holm"]


def quality_tests(rows: pd.DataFrame, censor_at: float, reps: int) -> pd.DataFrame:
    """T1 (every q against unguided, final success: the family; sustained steps: reported) and T2 (every q < 1
    against q = 1), one row each with its seeds, mean difference, interval and p-values."""
    labels = [g for g in _labels(rows) if g != UNGUIDED_LABEL]
    seeds = {g: set(rows.loc[rows["tags.method"] == g, "tags.seed"].astype(int)) for g in _labels(rows)}
    out = []
    for test, metric, pairs in (("T1", "final success", [(g, UNGUIDED_LABEL) for g in labels]),
                                ("T1 (reported)", "sustained steps to 0.7", [(g, UNGUIDED_LABEL) for g in labels]),
                                ("T2", "final success", [(g, "q=1") for g in labels if g != "q=1"])):
        for a, b in pairs:
            common = len(seeds.get(a, set()) & seeds.get(b, set()))
            if common < 2:
                out.append({"test": test, "a": a, "b": b, "metric": metric, "n": common})
                continue
            c = compare(rows, a, b, metric, censor_at, reps)
            one = _one_sided(c, METRICS[metric][1]) if test.startswith("T1") else math.nan
            out.append({"test": test, "a": a, "b": b, "metric": metric, "n": len(c.seeds),
                        "seeds": " ".join(map(str, c.seeds)), "mean_a": c.mean_a, "mean_b": c.mean_b,
                        "diff": c.diff, "diff_ci95": c.diff_ci, "p_two_sided": c.p_value, "p_one_sided": one,
                        "a_better_seeds": c.a_wins})
    df = pd.DataFrame(out, columns=TEST_COLUMNS)  # every column also before a quality has its pair
    for test in ("T1", "T1 (reported)"):
        fam = (df["test"] == test) & df["p_one_sided"].notna()
        if fam.any():
            df.loc[fam, "p_holm"] = holm(df.loc[fam, "p_one_sided"].tolist())
    return df


def answers(tests: pd.DataFrame, planned_seeds: int) -> dict[str, str]:
    """The protocol's two answers in words, each marked interim while a compared quality has fewer seeds than
    planned."""
    def interim(rows: pd.DataFrame) -> str:
        n = int(rows["n"].min()) if len(rows) else 0
        return "" if len(rows) and n >= planned_seeds else f" (interim: {n} of {planned_seeds} planned seeds)"

    t1 = tests[tests["test"] == "T1"]
    passed = t1[(t1["p_holm"] < ALPHA) & (t1["diff"] > 0)]
    qs = sorted(float(a.split("=")[1]) for a in passed["a"])
    t1_text = (f"guiding beats no guide from q = {qs[0]:g}" if qs else "no q resolved above no guide") + interim(t1)
    t2 = tests[(tests["test"] == "T2") & (tests["n"] >= 2)]
    matching = [a for a, d, h in zip(t2["a"], t2["diff"], t2["diff_ci95"])
                if d - h <= 0 <= d + h and d > -MATCH_MARGIN]
    t2_text = ("not resolved below the heuristic guide at " + ", ".join(matching) if matching
               else "every q < 1 resolved below the heuristic guide") + interim(tests[tests["test"] == "T2"])
    return {"T1": t1_text, "T2": t2_text if len(t2) else "not tested" + interim(t2)}


def observed_results(path: Path = OBSERVED) -> dict[str, tuple[float, float, int]]:
    """Table I's measured final success per method (mean, 95 % half-width, seeds) from its runs.csv."""
    if not Path(path).exists():
        return {}
    runs = pd.read_csv(path)
    out = {}
    for method, g in runs.groupby("tags.method"):
        mean, half, _ = mean_ci(g["metrics.final/success_rate"].to_numpy(dtype=float))
        out[str(method)] = (mean, half, len(g))
    return out


def observed_gains(path: Path = OBSERVED) -> dict[str, tuple[float, float, int]]:
    """Table I's measured gain of each guided method over unguided SAC + shaping, paired by seed (mean, 95 %
    half-width, common seeds): the quantity the curve predicts across seeds and sets, whose unguided levels differ."""
    if not Path(path).exists():
        return {}
    runs = pd.read_csv(path)
    final = runs.groupby(["tags.method", "tags.seed"])["metrics.final/success_rate"].first().unstack(0)
    if UNGUIDED not in final:
        return {}
    out = {}
    for method in final.columns.drop(UNGUIDED):
        diff = (final[method] - final[UNGUIDED]).dropna().to_numpy(dtype=float)
        if len(diff):
            mean, half, _ = mean_ci(diff)
            out[str(method)] = (mean, half, len(diff))
    return out


def _within(value: float, centre: float, half: float) -> str:
    if math.isnan(value) or math.isnan(centre) or math.isnan(half):
        return "–"
    return "yes" if abs(value - centre) <= half else "no"


def placement(curve: pd.DataFrame, offline: pd.DataFrame, observed: dict[str, tuple[float, float, int]],
              gains: dict[str, tuple[float, float, int]] | None = None) -> pd.DataFrame:
    """Each guide of PLACED at its offline progress share: the curve's final success there (linear interpolation
    between the mixture's points ordered by progress share; a share outside them is read at the nearer end and
    said so) and its gain over the curve's own unguided runs, beside its measured paper-scale result and gain over
    unguided (Table I's seeds and set), where one exists. The curve *predicts* a guide where the prediction lies in
    the measured 95 % interval: ``within`` on the level, ``gain_within`` on the gain (the fairer reading when the
    two seed sets' unguided levels differ)."""
    mix = curve[curve["q"].notna() & curve["progress_pct"].notna()].sort_values("progress_pct")
    base = curve.loc[curve["guide"] == UNGUIDED_LABEL, "final success"]
    unguided = float(base.iloc[0]) if len(base) else math.nan
    gains = gains or {}
    out = []
    for name, (method, what) in PLACED.items():
        row = offline[offline["proposer"] == name]
        share = float(row["progress_pct"].iloc[0]) if len(row) else math.nan
        rec = {"guide": what, "proposer": name, "decisions": int(row["n"].iloc[0]) if len(row) else 0,
               "valid_pct": float(row["valid_pct"].iloc[0]) if len(row) else math.nan, "progress_pct": share,
               "predicted": math.nan, "predicted_gain": math.nan, "note": ""}
        if len(mix) >= 2 and not math.isnan(share):
            xs, ys = mix["progress_pct"].to_numpy(), mix["final success"].to_numpy()
            rec["predicted"] = float(np.interp(share, xs, ys))
            rec["predicted_gain"] = rec["predicted"] - unguided
            rec["equivalent_q"] = float(np.interp(share, xs, mix["q"].to_numpy()))  # the mixture of that share
            if not xs.min() <= share <= xs.max():
                rec["note"] = "outside the curve's range: read at its end"
        if method in observed:
            rec["observed"], rec["observed_ci95"], rec["observed_n"] = observed[method]
        if method in gains:
            rec["observed_gain"], rec["observed_gain_ci95"], _ = gains[method]
        elif method is None:
            rec["note"] = ("not run at paper scale (no usable answer: llm_without_candidates/no_candidates); with no valid "
                           "proposal every guided step falls back to SAC's own action (guidance/mixer.py): in effect "
                           "unguided, which the curve's q = 0 end (random valid primitives) does not describe")
        rec["within"] = _within(rec["predicted"], rec.get("observed", math.nan), rec.get("observed_ci95", math.nan))
        rec["gain_within"] = _within(rec["predicted_gain"], rec.get("observed_gain", math.nan),
                                     rec.get("observed_gain_ci95", math.nan))
        out.append(rec)
    return pd.DataFrame(out)


def plot_quality_curve(curve: pd.DataFrame, placed: pd.DataFrame, out: Path, title: str) -> dict[str, Path]:
    """Final success and sustained steps to 0.7 against the offline progress share: the mixture's IQMs with
    their 95 % stratified-bootstrap intervals, unguided as a band, the placed guides' measured results marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from prompted_explore.analysis.curves import _save

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    mix = curve[curve["q"].notna()].sort_values("progress_pct")
    base = curve[curve["guide"] == UNGUIDED_LABEL]
    for ax, metric, scale in ((axes[0], "final success", 100), (axes[1], "sustained steps to 0.7", 1)):
        k = f"{metric} iqm"
        ax.errorbar(mix["progress_pct"], mix[k] * scale, yerr=[(mix[k] - mix[k + "_lo"]) * scale,
                    (mix[k + "_hi"] - mix[k]) * scale], fmt="o-", color="C0", capsize=3, label="mixture (IQM, 95 % CI)")
        for _, r in mix.iterrows():
            ax.annotate(f"q {r['q']:g} (n {r['n']})", (r["progress_pct"], r[k] * scale), textcoords="offset points",
                        xytext=(4, 6), fontsize=7)
        if len(base):
            b = base.iloc[0]
            ax.axhspan(b[k + "_lo"] * scale, b[k + "_hi"] * scale, color="0.85")
            ax.axhline(b[k] * scale, color="0.4", ls="--", label=f"unguided (IQM, n {b['n']})")
        if metric == "final success":  # the means the guides' predictions are interpolated on
            ax.plot(mix["progress_pct"], mix[metric] * scale, ":", color="C0", lw=1,
                    label="mixture (mean: the predictions' line)")
        ax.set_xlabel("offline progress share of the guide's proposals (%)")
        ax.set_ylabel("final success (%)" if scale == 100 else "sustained steps to 0.7 (censored at the budget)")
    llm = placed[placed["proposer"].str.startswith("embedded")]
    for i, (_, r) in enumerate(llm.iterrows()):
        if not math.isnan(r.get("observed", math.nan)):
            axes[0].errorbar([r["progress_pct"]], [r["observed"] * 100], yerr=[r["observed_ci95"] * 100], fmt="s",
                             color=f"C{i + 1}", capsize=3, label=f"{r['guide']}: Table I (mean, 95 % CI)")
        if not math.isnan(r["predicted"]):
            axes[0].plot([r["progress_pct"]], [r["predicted"] * 100], "x", color=f"C{i + 1}", ms=9,
                         label=f"{r['guide']}: the curve's prediction")
    axes[0].legend(fontsize=7, loc="lower right")
    axes[1].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, out, "guide_quality")


def _pct(v: float, half: float | None = None) -> str:
    if v is None or math.isnan(v):
        return "–"
    return f"{100 * v:.1f}" + (f" ± {100 * half:.1f}" if half is not None and not math.isnan(half) else "")


def _share(v: float) -> str:
    return "–" if math.isnan(v) else f"{v:.1f}"


def _steps(v: float) -> str:
    return "–" if math.isnan(v) else f"{v:,.0f}"


def curve_markdown(curve: pd.DataFrame) -> str:
    lines = ["| guide | progress % (offline) | seeds | final success % (mean ± 95 % CI) | IQM [95 % CI] | "
             "sustained steps to 0.7, IQM [95 % CI] | AUC, IQM [95 % CI] |", "|---|---|---|---|---|---|---|"]
    for _, r in curve.iterrows():
        fs, st, auc = "final success", "sustained steps to 0.7", "area under the eval curve"
        lines.append(f"| {r['guide']} | {_share(r['progress_pct'])} | "
                     f"{r['n']} ({r['seeds']}) | {_pct(r[fs], r[fs + ' ci95'])} | {_pct(r[fs + ' iqm'])} "
                     f"[{_pct(r[fs + ' iqm_lo'])}, {_pct(r[fs + ' iqm_hi'])}] | {_steps(r[st + ' iqm'])} "
                     f"[{_steps(r[st + ' iqm_lo'])}, {_steps(r[st + ' iqm_hi'])}] | {r[auc + ' iqm']:.3f} "
                     f"[{r[auc + ' iqm_lo']:.3f}, {r[auc + ' iqm_hi']:.3f}] |")
    return "\n".join(lines)


def tests_markdown(tests: pd.DataFrame, said: dict[str, str]) -> str:
    lines = ["| test | A − B | metric | seeds | A − B (mean ± 95 % CI) | p (one-sided) | p Holm | seeds A better |",
             "|---|---|---|---|---|---|---|---|"]
    for _, r in tests.iterrows():
        if r["n"] < 2:
            lines.append(f"| {r['test']} | {r['a']} − {r['b']} | {r['metric']} | {r['n']} | not tested | | | |")
            continue
        steps = r["metric"].startswith("sustained")
        diff = f"{r['diff']:+,.0f} ± {r['diff_ci95']:,.0f}" if steps else f"{100 * r['diff']:+.1f} ± {100 * r['diff_ci95']:.1f} pts"
        p1 = "" if math.isnan(r["p_one_sided"]) else f"{r['p_one_sided']:.4f}"
        ph = "" if math.isnan(r.get("p_holm", math.nan)) else f"{r['p_holm']:.4f}"
        lines.append(f"| {r['test']} | {r['a']} − {r['b']} | {r['metric']} | {r['n']} | {diff} | {p1} | {ph} | "
                     f"{int(r['a_better_seeds'])} of {int(r['n'])} |")
    return "\n".join([*lines, "", f"- **T1, the smallest quality at which guiding pays**: {said['T1']}.",
                      f"- **T2, matching the heuristic guide** (95 % interval contains 0, mean above −3 points): "
                      f"{said['T2']}."])


def _gain(v: float, half: float | None = None) -> str:
    if v is None or math.isnan(v):
        return "–"
    return f"{100 * v:+.1f}" + (f" ± {100 * half:.1f}" if half is not None and not math.isnan(half) else "")


def placement_markdown(placed: pd.DataFrame) -> str:
    lines = ["| guide | decisions | valid % | progress % | as the mixture at q | the curve predicts: final success % "
             "/ gain over unguided (pts) | measured at paper scale (Table I's seeds 0–4, tuned set): final success % / "
             "gain over unguided, paired | predicted inside the measured 95 % CI: level / gain | note |",
             "|---|---|---|---|---|---|---|---|---|"]
    for _, r in placed.iterrows():
        seen = (f"{_pct(r['observed'], r['observed_ci95'])} (n {int(r['observed_n'])})"
                if not math.isnan(r.get("observed", math.nan)) else "–")
        seen_gain = _gain(r.get("observed_gain", math.nan), r.get("observed_gain_ci95", math.nan))
        eq = r.get("equivalent_q", math.nan)
        lines.append(f"| {r['guide']} | {r['decisions']} | {r['valid_pct']:.1f} | {r['progress_pct']:.1f} | "
                     f"{'–' if math.isnan(eq) else f'{eq:.2f}'} | {_pct(r['predicted'])} / {_gain(r['predicted_gain'])} | "
                     f"{seen} / {seen_gain} | {r['within']} / {r['gain_within']} | {r['note']} |")
    return "\n".join([*lines, "", "The curve *predicts* a guide where its prediction lies inside the measured 95 % "
                       "interval; the gain reading subtracts each seed set's own unguided runs (the curve's seeds and "
                       "held-out set on one side, Table I's on the other), whose levels differ."])


def write_guide_quality(runs: pd.DataFrame, out: Path, budget: float, planned_seeds: int,
                        reps: int = 20_000) -> str:
    """guide_quality.{md,csv}, guide_quality_tests.csv, guide_quality_placement.csv and the figure into ``out``
    from ``runs`` (reproduce's runs table of the part); returns the markdown."""
    rows, offline = quality_runs(runs), offline_shares()
    curve = curve_table(rows, offline, budget, reps)
    tests = quality_tests(rows, budget, reps)
    said = answers(tests, planned_seeds)
    placed = placement(curve, offline, observed_results(), observed_gains())
    out.mkdir(parents=True, exist_ok=True)
    curve.to_csv(out / "guide_quality.csv", index=False)
    tests.to_csv(out / "guide_quality_tests.csv", index=False)
    placed.to_csv(out / "guide_quality_placement.csv", index=False)
    if len(curve):
        plot_quality_curve(curve, placed, out, "Final success against the guide's offline progress share "
                           "(mixture: seeds of the protocol, held-out set; squares: Table I)")
    md = "\n".join(["### The curve", "", curve_markdown(curve), "", "![guide quality](guide_quality.png)", "",
                    "### The protocol's tests", "", tests_markdown(tests, said), "",
                    "### The project's guides placed on the curve (exploratory: other seeds, other set)", "",
                    placement_markdown(placed)])
    (out / "guide_quality.md").write_text(md + "\n")
    return md
