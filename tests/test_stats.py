"""analysis.stats: rliable's IQM and probability of improvement, paired differences, censored steps."""

import warnings

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from prompted_explore.analysis import stats


def _runs(rows):
    return pd.DataFrame(rows, columns=["tags.method", "tags.seed", "metrics.final/success_rate",
                                       "curve/sustained_steps_to/0.7", "curve/auc"])


def test_evaluation_standard_error_at_the_threshold():
    assert stats.evaluation_standard_error(0.7, 30) == pytest.approx(0.0837, abs=1e-4)
    assert stats.evaluation_standard_error(0.7, 200) == pytest.approx(0.0324, abs=1e-4)


def test_iqm_drops_the_outer_quartiles_and_its_interval_is_reproducible():
    x = np.array([1.0, 2.0, 3.0, 4.0, 100.0])
    point, lo, hi = stats.iqm_interval(x, reps=2000)
    assert point == pytest.approx(3.0)  # scipy trim_mean(0.25): one run cut at each end
    assert 1.0 <= lo <= point <= hi <= 100.0
    np.random.seed(123)  # noqa: NPY002  (the global stream must be left alone)
    before = np.random.get_state()[1].copy()  # noqa: NPY002
    assert stats.iqm_interval(x, reps=2000) == (point, lo, hi)  # seeded: a function of the data alone
    assert (np.random.get_state()[1] == before).all()  # noqa: NPY002  and the caller's global stream is left where it was


@pytest.mark.parametrize("x, y", [
    (np.array([0.61, 0.7, 0.65, 0.8, 0.72]), np.array([0.5, 0.55, 0.6, 0.62, 0.58])),  # paired seeds, one size
    (np.array([0.6, 0.7, 0.7, 0.9]), np.array([0.7, 0.7, 0.65, 0.95, 0.6, 0.7, 0.8])),  # ties, unequal sizes
    (np.array([5200.0, 30000.0, 11000.0, 30000.0, 8000.0]), np.full(5, 30000.0)),  # censored steps
    (np.array([0.8]), np.array([0.75, 0.9])),  # one run
    (np.linspace(0.1, 0.9, 15), np.linspace(0.2, 0.8, 15)[::-1]),  # 15 runs: numpy's pairwise sums kick in
])
def test_the_vectorised_bootstrap_equals_rliables_bit_for_bit(x, y):
    """The fast intervals are rliable's own: the same resamples from the same seeded stream, the same statistic,
    arch's percentiles — equal as floats, not approximately (make tables stays byte-equal to its records)."""
    for seed in (0, 3):
        assert stats.iqm_interval(x, 500, seed) == stats.rliable_iqm_interval(x, 500, seed)
        assert stats.iqm_interval(y, 500, seed) == stats.rliable_iqm_interval(y, 500, seed)
        assert (stats.probability_of_improvement(x, y, 500, seed)
                == stats.rliable_probability_of_improvement(x, y, 500, seed))
    first, other = stats.bootstrap_indices((len(x),), 50, 0)[0], stats.bootstrap_indices((len(x),), 50, 1)[0]
    assert len(x) == 1 or not np.array_equal(first, other)  # the seed is used


def test_intervals_raise_no_deprecation_of_arch():
    """arch 7 deprecates the random_state rliable forwards (a FutureWarning on every interval); none is passed."""
    x, y = np.array([0.6, 0.7, 0.8, 0.9]), np.array([0.5, 0.7, 0.65, 0.95])
    with warnings.catch_warnings():
        warnings.simplefilter("error", FutureWarning)
        assert stats.iqm_interval(x, reps=200)[0] == pytest.approx(0.75)
        assert stats.probability_of_improvement(x, y, reps=200)[0] == pytest.approx(9.5 / 16)


def test_probability_of_improvement_is_mann_whitney_with_ties_half():
    x, y = np.array([0.6, 0.7, 0.8, 0.9]), np.array([0.5, 0.7, 0.65, 0.95])
    u = sps.mannwhitneyu(x, y, alternative="two-sided").statistic
    point, lo, hi = stats.probability_of_improvement(x, y, reps=2000)
    assert point == pytest.approx(u / (len(x) * len(y)))
    assert 0.0 <= lo <= point <= hi <= 1.0
    assert stats.probability_of_improvement(x, x, reps=200)[0] == pytest.approx(0.5)
    assert stats.probability_of_improvement(x + 1, x, reps=200)[0] == pytest.approx(1.0)


def test_compare_pairs_by_seed_and_censors_steps_never_reached():
    runs = _runs([
        ("a", 0, 0.80, 4000, 0.70), ("a", 1, 0.90, np.nan, 0.72), ("a", 2, 0.85, 6000, 0.71),
        ("b", 2, 0.70, 9000, 0.60), ("b", 1, 0.75, 12000, 0.62), ("b", 0, 0.60, 8000, 0.61),
        ("b", 3, 0.99, 1000, 0.90),  # no partner: left out of the paired comparison
    ])
    c = stats.compare(runs, "a", "b", "final success", censor_at=30000, reps=500)
    assert c.seeds == (0, 1, 2)
    assert c.diff == pytest.approx(np.mean([0.20, 0.15, 0.15]))
    half = sps.t.ppf(0.975, 2) * np.std([0.20, 0.15, 0.15], ddof=1) / np.sqrt(3)
    assert c.diff_ci == pytest.approx(half)
    assert c.p_value == pytest.approx(sps.ttest_rel([0.80, 0.90, 0.85], [0.60, 0.75, 0.70]).pvalue)
    assert c.a_wins == 3 and c.poi[0] == pytest.approx(1.0)
    s = stats.compare(runs, "a", "b", "sustained steps to 0.7", censor_at=30000, reps=500)
    # lower is better: a's seed 1 never sustained 0.7 -> 30,000 steps, worse than b's 12,000
    assert s.mean_a == pytest.approx((4000 + 30000 + 6000) / 3)
    assert s.diff == pytest.approx(np.mean([4000 - 8000, 30000 - 12000, 6000 - 9000]))  # A − B in steps: > 0 here
    assert s.a_wins == 2
    assert s.poi[0] == pytest.approx(6 / 9)  # a sooner than b in 6 of the 9 cross pairs


def test_compare_refuses_duplicate_seeds_and_too_few_pairs():
    dup = _runs([("a", 0, 0.8, 1, 0.5), ("a", 0, 0.7, 1, 0.5), ("b", 0, 0.6, 1, 0.5), ("b", 1, 0.6, 1, 0.5)])
    with pytest.raises(ValueError, match="appear twice"):
        stats.compare(dup, "a", "b", "final success", censor_at=30000)
    lone = _runs([("a", 0, 0.8, 1, 0.5), ("b", 0, 0.6, 1, 0.5), ("b", 1, 0.6, 1, 0.5)])
    with pytest.raises(ValueError, match="1 common seeds"):
        stats.compare(lone, "a", "b", "final success", censor_at=30000)


def test_a_missing_final_success_is_refused_naming_the_seed():
    """A NaN final success is a broken row (a FINISHED run always has one), not a value to average or censor."""
    runs = _runs([("a", 0, 0.8, 1, 0.5), ("a", 1, np.nan, 1, 0.5), ("b", 0, 0.6, 1, 0.5), ("b", 1, 0.6, 1, 0.5)])
    with pytest.raises(ValueError, match=r"a: metrics.final/success_rate is missing .* seeds \[1\]"):
        stats.compare(runs, "a", "b", "final success", censor_at=30000)
    with pytest.raises(ValueError, match="no column 'curve/auc'"):
        stats.compare(runs.drop(columns="curve/auc"), "a", "b", "area under the eval curve", censor_at=30000)


def test_cli_writes_the_table(tmp_path):
    rows = [(m, s, v + 0.01 * s, 5000 + 1000 * s, 0.6) for m, v in (("a", 0.8), ("b", 0.7)) for s in range(3)]
    _runs(rows).to_csv(tmp_path / "runs.csv", index=False)
    assert stats.main(["--runs-csv", str(tmp_path / "runs.csv"), "--pairs", "a:b", "--reps", "300",
                       "--out", str(tmp_path)]) == 0
    df = pd.read_csv(tmp_path / "comparisons.csv")
    assert list(df["metric"]) == list(stats.METRICS)
    assert df.loc[0, "diff_a_minus_b"] == pytest.approx(0.1)
    md = (tmp_path / "comparisons.md").read_text()
    assert "| a | b | final success | 3 | 81.0 | 71.0 | 10.0 ± 0.0 | 0.000 | – | – |" in md  # a constant gap: p = 0
    assert df["p_holm"].isna().all() and df["verdict"].isna().all()  # no family declared: nothing was a test


def test_the_declared_family_is_holm_adjusted_on_its_primary_metrics_only(tmp_path):
    rng = np.random.default_rng(0)
    rows = [(m, s, v + 0.05 * rng.standard_normal(), 5000 + 3000 * rng.standard_normal() + 2000 * (m == "c"), 0.6)
            for m, v in (("a", 0.8), ("b", 0.7), ("c", 0.75)) for s in range(5)]
    _runs(rows).to_csv(tmp_path / "runs.csv", index=False)
    assert stats.main(["--runs-csv", str(tmp_path / "runs.csv"), "--pairs", "a:b", "a:c", "c:b", "--family", "a:b", "a:c",
                       "--claimed", "a:b", "--reps", "200", "--out", str(tmp_path)]) == 0
    df = pd.read_csv(tmp_path / "comparisons.csv")
    tested = df["a"].eq("a") & df["metric"].isin(stats.PRIMARY_METRICS)
    assert tested.sum() == 4
    assert df.loc[tested, "p_holm"].tolist() == pytest.approx(stats.holm(df.loc[tested, "p_paired_t"].tolist()))
    assert (df.loc[tested, "p_holm"] >= df.loc[tested, "p_paired_t"]).all()
    assert df.loc[~tested, "p_holm"].isna().all()  # AUC and the untested pair c:b stay unadjusted, marked so
    assert set(df.loc[tested & df["b"].eq("b"), "verdict"]) <= {"confirmed", "not confirmed"}  # claimed: one-sided
    assert set(df.loc[tested & df["b"].eq("c"), "verdict"]) <= {"A better", "B better", "no difference resolved"}
    with pytest.raises(ValueError, match=r"claimed pairs \['c:b'\] are not in --family"):
        stats.main(["--runs-csv", str(tmp_path / "runs.csv"), "--pairs", "a:b", "c:b", "--family", "a:b",
                    "--claimed", "c:b", "--out", str(tmp_path)])
    with pytest.raises(ValueError, match=r"family pairs \['b:a'\] are not among --pairs"):
        stats.main(["--runs-csv", str(tmp_path / "runs.csv"), "--pairs", "a:b", "--family", "b:a", "--out", str(tmp_path)])


def test_holm_adjusts_a_family_of_p_values():
    assert stats.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert stats.holm([0.5, 0.9]) == pytest.approx([1.0, 1.0])  # 2 x 0.5, capped at 1; monotone


@pytest.mark.parametrize(("p", "a_better", "claimed", "verdict"), [
    (0.01, True, True, "confirmed"), (0.01, False, True, "not confirmed"), (0.2, True, True, "not confirmed"),
    (0.01, True, False, "A better"), (0.01, False, False, "B better"), (0.06, True, False, "no difference resolved"),
    (float("nan"), True, True, ""),
])
def test_the_pre_registered_decision_rule(p, a_better, claimed, verdict):
    assert stats.decide(p, a_better, claimed) == verdict


def _window_runs(success: dict[int, list[float]], sustained: dict[int, list[float]]) -> pd.DataFrame:
    """runs.csv rows of a window study: the heuristic guide at each T (T = 0: sac_shaping), five seeds."""
    rows = []
    for t, values in success.items():
        for seed, (s, steps) in enumerate(zip(values, sustained[t])):
            rows.append({"tags.method": "sac_shaping" if t == 0 else "heuristic_sac_shaping", "tags.seed": seed,
                         "params.guidance.t_guide": t, "metrics.final/success_rate": s,
                         "curve/sustained_steps_to/0.7": steps, "curve/auc": s - 0.1})
    return pd.DataFrame(rows)


def test_the_window_claim_is_answered_by_its_stated_rule():
    from prompted_explore.analysis import window_claims

    noise = [0.01, -0.02, 0.015, -0.005, 0.0]
    default = [0.86 + n for n in noise]
    success = {0: [0.65 + n for n in noise], 1000: [0.74 + 2 * n for n in noise], 5000: default,
               20000: [0.87 - n for n in noise]}
    sustained = {0: [20_000.0, 25_000, float("nan"), 18_000, 30_000], 1000: [6_000.0, 7_500, 5_000, 8_000, 6_500],
                 5000: [4_000.0, 4_500, 3_500, 4_000, 3_750], 20000: [10_000.0, 11_000, 9_500, 12_000, 10_500]}
    runs = _window_runs(success, sustained)
    df, answers = window_claims.window_tests(runs, ["heuristic_sac_shaping"], reps=500)
    assert answers == {"heuristic_sac_shaping": "yes"}  # shorter: less success and later; longer: later
    tested = df[df["p_holm"].notna()]
    assert len(tested) == 4 and set(tested["b"]) == {"heuristic_sac_shaping@T1000", "heuristic_sac_shaping@T20000"}
    assert df.loc[df["b"] == "heuristic_sac_shaping@T0", "p_holm"].isna().all()  # reported, not tested
    long_success = df[(df["b"] == "heuristic_sac_shaping@T20000") & (df["metric"] == "final success")]
    assert long_success["verdict"].item() == "not confirmed"  # the long window did not lose final success
    # the same runs without the long window: one side cannot be tested
    _, answers = window_claims.window_tests(runs[runs["params.guidance.t_guide"] != 20000], ["heuristic_sac_shaping"],
                                          reps=500)
    assert answers == {"heuristic_sac_shaping": "not tested (long window missing)"}
    # a long window no worse than the default on both metrics: only the short side holds
    runs.loc[runs["params.guidance.t_guide"] == 20000, "curve/sustained_steps_to/0.7"] = sustained[5000]
    _, answers = window_claims.window_tests(runs, ["heuristic_sac_shaping"], reps=500)
    assert answers == {"heuristic_sac_shaping": "partly (short)"}
    one_seed = runs[(runs["params.guidance.t_guide"] != 1000) | (runs["tags.seed"] == 0)]
    df, answers = window_claims.window_tests(one_seed, ["heuristic_sac_shaping"], reps=500)
    assert answers == {"heuristic_sac_shaping": "not tested (short window missing)"}  # one seed is no pair
    assert "heuristic_sac_shaping@T1000" not in set(df["b"])
    md = window_claims.tests_markdown(df, answers)
    assert "**heuristic_sac_shaping: not tested (short window missing)**" in md and "| heuristic_sac_shaping@T5000 |" in md
    # a sweep planning more seeds than the runs have: the same answer, marked interim until every seed is in
    _, answers = window_claims.window_tests(runs, ["heuristic_sac_shaping"], reps=500, planned={"heuristic_sac_shaping": 5})
    assert answers == {"heuristic_sac_shaping": "partly (short)"}
    two = runs[runs["tags.seed"] < 2]
    _, answers = window_claims.window_tests(two, ["heuristic_sac_shaping"], reps=500, planned={"heuristic_sac_shaping": 5})
    assert answers["heuristic_sac_shaping"].endswith("(interim: 2 of 5 planned seeds)")


def test_the_seed_spread_and_the_paired_test_of_equal_variances():
    from prompted_explore.analysis import seed_spread

    x = np.array([0.80, 0.84, 0.82, 0.86, 0.83])
    sd, lo, hi = seed_spread.sd_interval(x)
    assert sd == pytest.approx(np.std(x, ddof=1))
    assert lo == pytest.approx(sd * np.sqrt(4 / sps.chi2.ppf(0.975, 4))) and hi == pytest.approx(sd * np.sqrt(4 / sps.chi2.ppf(0.025, 4)))
    assert seed_spread.pitman_morgan(x, x + 0.1) == 1.0  # a shift: equal variances exactly
    wide = np.array([0.50, 0.75, 0.62, 0.90, 0.58])
    p = seed_spread.pitman_morgan(x, wide)
    assert p == seed_spread.pitman_morgan(wide, x) and p < 0.05  # symmetric; a 7x larger SD is resolved on 5 pairs
    # the statistic is r(X + Y, X - Y); by hand for one case
    s, d = x + wide, x - wide
    r = np.corrcoef(s, d)[0, 1]
    assert p == pytest.approx(2 * sps.t.sf(abs(r) * np.sqrt(3 / (1 - r * r)), 3))
    assert np.isnan(seed_spread.pitman_morgan(x[:2], wide[:2]))  # two pairs test nothing
    runs = pd.DataFrame({"tags.method": ["llm_sac_shaping"] * 5 + ["sac_shaping"] * 5 + ["llm_sac_ppo_gate"] * 2,
                         "tags.seed": [*range(5), *range(5), 0, 1],
                         "metrics.final/success_rate": [*x, *wide, 0.8, 0.9]})
    df = seed_spread.spread_table(runs, ["llm_sac_shaping", "llm_sac_ppo_gate", "sac_shaping", "random_sac_shaping"])
    assert df["method"].tolist() == ["llm_sac_shaping", "llm_sac_ppo_gate", "sac_shaping"]  # only those present
    llm = df.iloc[0]
    assert llm["sd_pp"] == pytest.approx(100 * sd) and llm["sd_ratio_to_reference"] == pytest.approx(sd / np.std(wide, ddof=1))
    assert llm["p_pitman_morgan"] == pytest.approx(p)
    gate = df.iloc[1]
    assert gate["paired_seeds"] == 2 and np.isnan(gate["p_pitman_morgan"])  # ratio on seeds 0-1 only, untested
    assert gate["sd_ratio_to_reference"] == pytest.approx(np.std([0.8, 0.9], ddof=1) / np.std(wide[:2], ddof=1))
    md = seed_spread.to_markdown(df)
    assert "| llm_sac_ppo_gate | 2 |" in md and "| sac_shaping | 5 |" in md
    with pytest.raises(ValueError, match="appear twice"):
        seed_spread.spread_table(pd.concat([runs, runs.iloc[:1]]), ["llm_sac_shaping"])


def test_the_seed_spread_cli_writes_its_table(tmp_path):
    from prompted_explore.analysis import seed_spread

    runs = pd.DataFrame({"tags.method": ["heuristic_sac_shaping"] * 6 + ["sac_shaping"] * 3,
                         "tags.seed": [0, 1, 2, 0, 1, 2, 0, 1, 2], "params.guidance.t_guide": [5000] * 3 + [1000] * 3 + [0] * 3,
                         "metrics.final/success_rate": [0.86, 0.85, 0.87, 0.7, 0.8, 0.6, 0.6, 0.7, 0.65]})
    runs.to_csv(tmp_path / "runs.csv", index=False)
    assert seed_spread.main(["--runs-csv", str(tmp_path / "runs.csv"), "--out", str(tmp_path / "out")]) == 0
    df = pd.read_csv(tmp_path / "out" / "seed_spread.csv")
    assert df["method"].tolist() == ["heuristic_sac_shaping", "sac_shaping"]  # the window's other runs dropped
    assert df.loc[0, "sd_pp"] == pytest.approx(1.0) and df.loc[0, "seeds"] == 3
    assert "| heuristic_sac_shaping | 3 |" in (tmp_path / "out" / "seed_spread.md").read_text()


def test_the_domain_effect_pairs_one_methods_seeds_across_numeric_domains(tmp_path):
    from prompted_explore.analysis import domain_effect

    seeds = range(5)
    base = [0.60, 0.66, 0.70, 0.63, 0.68]
    rows = [{"run_id": f"{d}{s}", "tags.method": m, "tags.seed": s, "numeric_domain": d,
             "metrics.final/success_rate": base[s] + shift + (0.01 * s if d == "amd" else 0.0),
             "curve/sustained_steps_to/0.7": 10_000.0 + 1_000 * s, "curve/auc": 0.5}
            for m, shift in (("sac_shaping", 0.0), ("heuristic_sac_shaping", 0.2))
            for d in ("intel", "amd") for s in seeds if not (m == "heuristic_sac_shaping" and d == "amd")]
    runs = pd.DataFrame(rows)
    df = domain_effect.domain_effect(pd.concat([runs, runs.iloc[:3]]), ["sac_shaping", "heuristic_sac_shaping"],
                                     reps=500)  # a run listed twice counts once
    assert set(zip(df["a"], df["b"])) == {("sac_shaping@amd", "sac_shaping@intel")}  # one domain: no pair
    success = df[df["metric"] == "final success"].iloc[0]
    assert success["n"] == 5 and success["diff_a_minus_b"] == pytest.approx(0.02)  # mean of 0.01 * seed
    assert df["p_holm"].isna().all()  # reported, not tested
    with pytest.raises(ValueError, match="numeric_domain"):
        domain_effect.by_domain(runs.drop(columns="numeric_domain"), ["sac_shaping"])
    with pytest.raises(ValueError, match="have no numeric_domain"):
        domain_effect.by_domain(runs.assign(numeric_domain=None), ["sac_shaping"])
    with pytest.raises(ValueError, match="two numeric domains"):
        domain_effect.domain_effect(runs, ["heuristic_sac_shaping"], reps=500)
    runs.to_csv(tmp_path / "runs.csv", index=False)
    assert domain_effect.main(["--runs-csv", str(tmp_path / "runs.csv"), "--methods", "sac_shaping",
                               "--reps", "500", "--out", str(tmp_path / "out")]) == 0
    assert "| sac_shaping@amd | sac_shaping@intel | final success | 5 |" in (tmp_path / "out/domain_effect.md").read_text()
