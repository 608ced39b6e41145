"""The guide-quality study (issue 46.3/46.4): its plan, its launch (every quality of one seed in one multirun, each
in a folder of its own), its registered tests against values computed by hand, the LLM guides' placement by
interpolation, and the whole part run end to end on tiny real runs."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from prompted_explore.analysis import guide_quality as gq
from prompted_explore.campaign import reproduce


def test_the_part_plans_the_protocols_thirty_runs_unguided_first():
    jobs = reproduce.planned_jobs(reproduce.PROFILES["paper"], ["guide_quality"])["guide_quality"]
    assert len(jobs) == 30 and len(set(jobs)) == 30
    assert jobs[:5] == [("sac_shaping", s, ("eval_set=heldout",)) for s in (10, 11, 12, 13, 14)]
    assert {o[-1] for m, _, o in jobs[5:]} == {f"proposer.q={q}" for q in ("0", "0.25", "0.5", "0.75", "1")}
    assert {m for m, _, _ in jobs[5:]} == {"mixture_sac_shaping"}


def test_qualities_of_the_same_seeds_share_one_multirun_and_one_folder(monkeypatch):
    jobs = reproduce.planned_jobs(reproduce.PROFILES["paper"], ["guide_quality"])["guide_quality"]
    groups = reproduce.launch_groups(jobs)
    assert [(g[0], g[1], g[3]) for g in groups] == [
        (["sac_shaping"], (10, 11, 12, 13, 14), "eval_set-heldout"),
        (["mixture_sac_shaping"], (10, 11, 12, 13, 14), "eval_set-heldout_proposer.q")]
    assert groups[1][2] == ("eval_set=heldout", "proposer.q=0,0.25,0.5,0.75,1")
    # a later invocation missing only some qualities resumes in the same folder
    later = reproduce.launch_groups([j for j in jobs if j[0] != "sac_shaping" and j[2][-1] in ("proposer.q=0.5",
                                                                                              "proposer.q=1")])
    assert [(g[2], g[3]) for g in later] == [(("eval_set=heldout", "proposer.q=0.5,1"), "eval_set-heldout_proposer.q")]
    commands = []
    monkeypatch.setattr(reproduce.subprocess, "run", lambda cmd, **kw: commands.append(cmd))
    reproduce.launch(jobs, reproduce.PROFILES["paper"], [], "sqlite:///x.db", 2)
    assert len(commands) == 2
    mix = commands[1]
    # the seed varies slowest (Hydra sweeps the first override slowest): a seed's five qualities finish together
    assert mix.index("seed=10,11,12,13,14") < mix.index("proposer.q=0,0.25,0.5,0.75,1")


def test_the_mixtures_runs_of_one_seed_are_named_by_their_quality():
    from prompted_explore.run.config_compose import compose_train

    names = {compose_train(["experiment=mixture_sac_shaping", "seed=10", f"proposer.q={q}"]).run_name
             for q in (0, 0.5, 1)}
    assert names == {"mixture_sac_shaping__q0__seed10", "mixture_sac_shaping__q0.5__seed10",
                     "mixture_sac_shaping__q1__seed10"}


def _runs(values: dict[str, list[float]], steps: dict[str, list[float]] | None = None) -> pd.DataFrame:
    rows = []
    for guide, finals in values.items():
        for i, v in enumerate(finals):
            method = "sac_shaping" if guide == "unguided" else "mixture_sac_shaping"
            q = math.nan if guide == "unguided" else float(guide)
            rows.append({"run_id": f"{guide}-{i}", "tags.method": method, "tags.seed": 10 + i, "params.proposer.q": q,
                         "metrics.final/success_rate": v, "curve/auc": v / 2,
                         "curve/sustained_steps_to/0.7": (steps or {}).get(guide, [np.nan] * 5)[i]})
    return pd.DataFrame(rows)


UNG = [0.60, 0.62, 0.64, 0.66, 0.68]
VALUES = {"unguided": UNG, "0": [0.59, 0.63, 0.62, 0.65, 0.69], "0.5": [0.70, 0.69, 0.75, 0.74, 0.80],
          "1": [0.86, 0.88, 0.85, 0.90, 0.87]}


def test_t1_is_a_one_sided_paired_t_holm_adjusted_over_the_qualities():
    tests = gq.quality_tests(gq.quality_runs(_runs(VALUES)), censor_at=30_000, reps=200)
    t1 = tests[tests["test"] == "T1"].set_index("a")
    by_hand = {q: sps.ttest_rel(VALUES[q], UNG, alternative="greater").pvalue for q in ("0", "0.5", "1")}
    for q, p in by_hand.items():
        assert t1.loc[f"q={float(q):g}", "p_one_sided"] == pytest.approx(p, rel=1e-9)
    order = sorted(by_hand, key=by_hand.get)  # Holm by hand: (m - rank) p, running max
    holm, running = {}, 0.0
    for rank, q in enumerate(order):
        running = max(running, min(1.0, (3 - rank) * by_hand[q]))
        holm[q] = running
    for q in by_hand:
        assert t1.loc[f"q={float(q):g}", "p_holm"] == pytest.approx(holm[q], rel=1e-9)
    said = gq.answers(tests, planned_seeds=5)
    assert said["T1"] == "guiding beats no guide from q = 0.5"  # q 0 does not pass; 0.5 and 1 do
    # the steps family: every run censored at the budget, no difference
    steps = tests[tests["test"] == "T1 (reported)"]
    assert (steps["diff"] == 0).all() and (steps["p_one_sided"] == 1.0).all()


def test_t2_matches_only_where_the_interval_holds_zero_and_the_mean_is_above_minus_three_points():
    values = {**VALUES, "0.75": [0.87, 0.86, 0.86, 0.89, 0.88]}  # +0.2 points on average: matches
    tests = gq.quality_tests(gq.quality_runs(_runs(values)), censor_at=30_000, reps=200)
    t2 = tests[tests["test"] == "T2"].set_index("a")
    d = np.array(values["0.75"]) - np.array(values["1"])
    assert t2.loc["q=0.75", "diff"] == pytest.approx(d.mean())
    half = sps.t.ppf(0.975, 4) * d.std(ddof=1) / math.sqrt(5)
    assert t2.loc["q=0.75", "diff_ci95"] == pytest.approx(half)
    assert gq.answers(tests, planned_seeds=5)["T2"] == "not resolved below the heuristic guide at q=0.75"
    # three seeds of five: every answer says it is interim
    short = gq.quality_tests(gq.quality_runs(_runs({k: v[:3] for k, v in values.items()})), 30_000, 200)
    assert all("interim: 3 of 5" in a for a in gq.answers(short, planned_seeds=5).values())


def test_a_quality_with_fewer_than_two_common_seeds_is_not_tested():
    runs = _runs({"unguided": UNG, "0.5": [0.7]})
    tests = gq.quality_tests(gq.quality_runs(runs), 30_000, 200)
    assert tests["n"].tolist() == [1, 1, 0]  # T1 on one common seed (both metrics); T2: no q = 1 run at all
    assert gq.answers(tests, 5)["T1"].startswith("no q resolved")


def test_with_only_the_unguided_runs_in_every_answer_is_interim_and_nothing_is_placed(tmp_path):
    md = gq.write_guide_quality(_runs({"unguided": UNG[:2]}), tmp_path, budget=30_000, planned_seeds=5, reps=200)
    assert "| unguided | – | 2 (10 11) | 61.0 ± 12.7 |" in md
    assert "no q resolved above no guide (interim: 0 of 5 planned seeds)" in md
    placed = pd.read_csv(tmp_path / "guide_quality_placement.csv")
    assert placed["predicted"].isna().all() and (tmp_path / "guide_quality.png").exists()


def test_the_guides_are_read_off_the_curve_between_the_two_points_around_them():
    curve = pd.DataFrame({"guide": ["unguided", "q=0", "q=0.5", "q=1"], "q": [math.nan, 0, 0.5, 1],
                          "progress_pct": [math.nan, 0.0, 40.0, 80.0], "final success": [0.66, 0.60, 0.70, 0.90]})
    offline = pd.DataFrame({"proposer": ["embedded", "embedded_geometry", "embedded_no_candidates", "heuristic"],
                            "n": [240, 240, 30, 240], "valid_pct": [98.0, 49.0, 0.0, 91.7],
                            "progress_pct": [60.0, 2.0, 0.0, 85.0], "worse_pct": [3.0, 14.0, 0.0, 1.2]})
    placed = gq.placement(curve, offline, {"llm_sac_shaping": (0.82, 0.03, 5)},
                          {"llm_sac_shaping": (0.20, 0.05, 5)}).set_index("proposer")
    assert placed.loc["embedded", "predicted"] == pytest.approx(0.80)  # halfway between 0.70 and 0.90
    assert placed.loc["embedded", "predicted_gain"] == pytest.approx(0.80 - 0.66)  # over the curve's unguided
    assert placed.loc["embedded", "within"] == "yes"  # 0.80 inside 0.82 ± 0.03
    assert placed.loc["embedded", "gain_within"] == "no"  # +0.14 outside +0.20 ± 0.05
    assert placed.loc["embedded_geometry", "within"] == "–"  # nothing measured to compare with
    assert placed.loc["embedded", "equivalent_q"] == pytest.approx(0.75)
    assert placed.loc["embedded", "observed"] == 0.82 and placed.loc["embedded", "observed_n"] == 5
    assert placed.loc["embedded_geometry", "predicted"] == pytest.approx(0.60 + 0.10 * 2 / 40)
    assert "not run at paper scale" in placed.loc["embedded_no_candidates", "note"]
    assert placed.loc["heuristic", "predicted"] == pytest.approx(0.90)
    assert "outside the curve's range" in placed.loc["heuristic", "note"]
    assert math.isnan(placed.loc["random", "progress_pct"])  # not scored in this offline table: nothing placed


def test_table_is_measured_gains_are_paired_by_seed(tmp_path):
    runs = pd.DataFrame({"tags.method": ["sac_shaping"] * 3 + ["llm_sac_shaping"] * 3 + ["heuristic_sac_shaping"],
                         "tags.seed": [0, 1, 2, 0, 1, 2, 0],
                         "metrics.final/success_rate": [0.6, 0.7, 0.65, 0.8, 0.8, 0.9, 0.9]})
    runs.to_csv(tmp_path / "runs.csv", index=False)
    gains = gq.observed_gains(tmp_path / "runs.csv")
    mean, half, n = gains["llm_sac_shaping"]
    assert n == 3 and mean == pytest.approx((0.2 + 0.1 + 0.25) / 3)
    assert half == pytest.approx(sps.t.ppf(0.975, 2) * np.std([0.2, 0.1, 0.25], ddof=1) / math.sqrt(3))
    assert gains["heuristic_sac_shaping"][2] == 1 and "sac_shaping" not in gains


def test_the_committed_offline_scores_give_every_mixture_point_its_share():
    offline = gq.offline_shares()
    shares = {q: gq._progress_of(offline, gq.quality_label(q)) for q in (0, 0.25, 0.5, 0.75, 1)}
    assert shares[0] < shares[0.25] < shares[0.5] < shares[0.75] < shares[1]
    assert set(offline["proposer"]) >= {"embedded", "embedded_geometry", "embedded_no_candidates", "heuristic"}


def test_the_part_end_to_end_on_tiny_real_runs(tmp_path, monkeypatch):
    """Three tiny runs (unguided, q 0, q 1 on one seed) launched by reproduce, then the part's report from them."""
    monkeypatch.setitem(reproduce.PROFILES, "tiny", {"budget": "quick", "seeds": [10], "t_guide": [], "guides": [],
                                                     "quality_seeds": [10]})
    monkeypatch.setitem(reproduce.GUIDE_QUALITY, "q", ["0", "1"])
    tiny = ["budget.total_steps=100", "budget.eval_every=50", "budget.eval_episodes=2", "budget.final_eval_episodes=2",
            "budget.checkpoint_every=0", "algo.learning_starts=50", "algo.batch_size=16", "logger.gif=false",
            "guidance.t_guide=60"]
    out, runs_dir = tmp_path / "results", tmp_path / "runs"
    args = ["--profile", "tiny", "--parts", "guide_quality", "--tracking-uri", f"sqlite:///{tmp_path}/mlflow.db",
            "--out", str(out), "--n-jobs", "1", "--runs-dir", str(runs_dir), *tiny]
    assert reproduce.main(args) == 0
    for name in ("mixture_sac_shaping__q0__seed10", "mixture_sac_shaping__q1__seed10"):
        assert (runs_dir / "quick" / "eval_set-heldout_proposer.q" / name / "identity.json").exists(), name
    runs = pd.read_csv(out / "runs.csv")
    assert sorted(runs["params.proposer.q"].dropna()) == [0.0, 1.0] and len(runs) == 3
    curve = pd.read_csv(out / "guide_quality.csv")
    assert curve["guide"].tolist() == ["unguided", "q=0", "q=1"] and (curve["n"] == 1).all()
    assert curve.loc[1:, "progress_pct"].tolist() == [gq._progress_of(gq.offline_shares(), g) for g in ("q=0", "q=1")]
    md = (out / "guide_quality.md").read_text()
    assert "not tested" in md and "interim: 1 of 1" not in md  # one seed: nothing paired to test
    assert (out / "guide_quality.png").exists() and "How good must a guide be" in (out / "summary.md").read_text()


def test_the_mixture_at_q_1_trains_exactly_as_the_heuristic_guide(tmp_path):
    """The protocol's check: mixture(1) proposes what the heuristic guide proposes, call for call, so its run is the
    heuristic-guided run metric for metric (at q = 0.75 the same check fails: it discriminates)."""
    import json

    import mlflow

    from prompted_explore.train import train
    from run_fingerprint import SHAPES, _cfg, fingerprint

    client = mlflow.tracking.MlflowClient(tracking_uri=f"sqlite:///{tmp_path}/mlflow.db")
    heuristic = SHAPES["guided_sac"]  # experiment=heuristic_sac_shaping, a short window
    mixture = [o.replace("heuristic_sac_shaping", "mixture_sac_shaping") for o in heuristic]
    want = fingerprint(client, train(_cfg(heuristic, tmp_path, "heuristic")))
    got = fingerprint(client, train(_cfg([*mixture, "proposer.q=1"], tmp_path, "mixture_q1")))
    assert json.dumps(got["metrics"]) == json.dumps(want["metrics"]) and got["success_rate"] == want["success_rate"]
    assert sum(got["action_sources"].values()) == sum(want["action_sources"].values())
