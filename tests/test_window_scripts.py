"""analysis.window_guides and analysis.window_vs_policy: the exploratory window comparisons pair the right runs
by seed and window, and their differences are the hand-computed ones."""


import pandas as pd
import pytest

from prompted_explore.analysis import window_guides, window_vs_policy
from prompted_explore.analysis.stats import comparisons


def _run(method: str, seed: int, t: int, success: float, steps: float | None) -> dict:
    return {"tags.method": method, "tags.seed": seed, "params.guidance.t_guide": t,
            "metrics.final/success_rate": success, "curve/sustained_steps_to/0.7": steps, "curve/auc": success - 0.1}


@pytest.fixture()
def runs() -> pd.DataFrame:
    rows = [_run("sac_shaping", s, 0, 0.6 + 0.01 * s, None) for s in range(3)]
    rows += [_run("heuristic_sac_shaping", s, t, 0.85 + 0.01 * s, 4000.0) for s in range(3) for t in (1000, 5000)]
    rows += [_run("llm_sac_shaping", s, 5000, 0.80 + 0.02 * s, 5000.0 + 500 * s) for s in range(3)]
    rows += [_run("llm_sac_shaping", 0, 1000, 0.7, None)]  # one common seed only: no paired test at T = 1,000
    return pd.DataFrame(rows)


def test_windows_are_paired_only_where_both_guides_share_two_seeds(runs):
    labelled = window_guides.label_by_window(runs)
    assert "sac_shaping" not in set(labelled["tags.method"])
    assert {"llm_sac_shaping@T5000", "heuristic_sac_shaping@T1000", "llm_sac_shaping@T1000"} <= set(labelled["tags.method"])
    assert window_guides.common_windows(labelled) == [5000]


def test_llm_minus_heuristic_is_the_per_seed_difference(runs):
    labelled = window_guides.label_by_window(runs)
    df = comparisons(labelled, [("llm_sac_shaping@T5000", "heuristic_sac_shaping@T5000")], 30_000, reps=50)
    final = df[df["metric"] == "final success"].iloc[0]
    # per seed: 0.80 − 0.85, 0.82 − 0.86, 0.84 − 0.87 → −0.05, −0.04, −0.03
    assert final["diff_a_minus_b"] == pytest.approx(-0.04)
    assert final["a_better_seeds"] == 0 and final["seeds"] == "0 1 2"
    steps = df[df["metric"] == "sustained steps to 0.7"].iloc[0]
    assert steps["diff_a_minus_b"] == pytest.approx(1500.0)  # 1,000, 1,500, 2,000 steps later


def test_a_window_against_the_policy_pairs_by_seed(runs):
    policy = pd.Series({0: 86.0, 1: 86.0, 2: 90.0})
    table = window_vs_policy.per_window(runs[runs["tags.method"] != "llm_sac_shaping"], policy).set_index("t_guide")
    assert table.loc[5000, "seeds"] == 3
    # heuristic-guided 85, 86, 87 % against 86, 86, 90 %: −1, 0, −3
    assert table.loc[5000, "diff_points"] == pytest.approx(-4 / 3)
    assert table.loc[5000, "seeds_above"] == 0
    assert table.loc[0, "diff_points"] == pytest.approx(((60 - 86) + (61 - 86) + (62 - 90)) / 3)
