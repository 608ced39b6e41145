"""Reading a guide's expected result off the committed guide-quality curve (analysis/place_guide, run by make
eval-proposer): at a mixture point it gives that q's final success, between two points their interpolation, beyond
the measured range the nearer end (said so), and a guide that is never valid is read as unguided."""

from __future__ import annotations

import pandas as pd
import pytest

from prompted_explore.analysis import place_guide as pg


@pytest.fixture(scope="module")
def curve():
    return pd.read_csv(pg.CURVE)


def test_a_mixture_point_reads_its_own_result_and_a_share_between_two_reads_their_interpolation(curve):
    mix = curve[curve["q"].notna()].sort_values("progress_pct").reset_index(drop=True)
    unguided = float(curve.loc[curve["guide"] == "unguided", "final success"].iloc[0])
    at = pg.read_off(curve, float(mix.loc[2, "progress_pct"]), 80.0)
    assert at["q"] == pytest.approx(mix.loc[2, "q"]) and at["final"] == pytest.approx(mix.loc[2, "final success"])
    assert at["gain"] == pytest.approx(at["final"] - unguided) and at["note"] == ""
    mid = pg.read_off(curve, float(mix.loc[1:2, "progress_pct"].mean()), 80.0)
    assert mid["final"] == pytest.approx(mix.loc[1:2, "final success"].mean())
    assert mid["q"] == pytest.approx(mix.loc[1:2, "q"].mean())


def test_outside_the_range_reads_the_end_and_never_valid_reads_unguided(curve):
    top = pg.read_off(curve, 99.0, 99.0)
    assert top["q"] == 1.0 and "outside" in top["note"]
    never = pg.read_off(curve, 0.0, 0.0)
    assert never["gain"] == 0.0 and "unguided" in never["note"]


def test_the_command_places_every_proposer_of_a_benchmark_summary(tmp_path, capsys):
    summary = tmp_path / "summary.csv"
    pd.DataFrame({"proposer": ["mine [decisions]", "silent [decisions]"], "n": [240, 240],
                  "valid_pct": [90.0, 0.0], "progress_pct": [50.0, 0.0]}).to_csv(summary, index=False)
    pg.main([str(summary)])
    out = capsys.readouterr().out.splitlines()
    assert out[1].startswith("  mine [decisions]: valid 90.0 %, progress 50.0 % of 240 -> as the mixture at q 0.")
    assert "points over unguided" in out[1] and "i.e. unguided" in out[2]
    (tmp_path / "other.csv").write_text("proposer,score\nmine,1\n")
    with pytest.raises(SystemExit, match="lacks n, valid_pct, progress_pct"):
        pg.main([str(tmp_path / "other.csv")])
    with pytest.raises(SystemExit, match="not found"):
        pg.main([str(tmp_path / "absent.csv")])
