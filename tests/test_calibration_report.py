"""The calibration table (analysis.calibration) on a small synthetic store: one row per variant in
design order, per-seed success, push shares per level, steps to 0.5 / 0.7, failed runs left out;
and every calibration variant composes with the levers it says it sets."""

import pytest

from prompted_explore.analysis.calibration import main, variant_rows
from prompted_explore.analysis.curves import success_curves
from prompted_explore.analysis.table import load_runs
from prompted_explore.core.project import CONF
from prompted_explore.run.config_compose import compose_train

VARIANTS = sorted(p.stem for p in (CONF / "calib").glob("*.yaml"))

# variant -> seed -> (final success, pushes per level, grasps per level, eval history)
RUNS = {
    "c10_light": {0: (0.5, (1, 6, 9), (9, 4, 1), [(2000, 0.4), (4000, 0.5)]),
                  1: (0.7, (2, 5, 8), (8, 5, 2), [(2000, 0.6), (4000, 0.8)])},
    "c2_sparse": {0: (0.8, (0, 2, 4), (10, 8, 6), [(2000, 0.7), (4000, 0.9)])},
}


def _store(uri: str) -> None:
    from mlflow.tracking import MlflowClient

    client = MlflowClient(tracking_uri=uri)
    exp = client.create_experiment("prompted-explore")
    for variant, seeds in RUNS.items():
        for seed, (succ, pushes, grasps, history) in seeds.items():
            rid = client.create_run(exp, tags={"method": "sac_shaping", "seed": str(seed)}).info.run_id
            client.log_param(rid, "variant", variant)
            for step, value in history:
                client.log_metric(rid, "eval/success_rate", value, step=step)
            client.log_metric(rid, "final/success_rate", succ)
            for lv, p, g in zip(("low", "medium", "high"), pushes, grasps):
                client.log_metric(rid, f"final/pushes/{lv}", p)
                client.log_metric(rid, f"final/grasps/{lv}", g)
            client.log_metric(rid, "final/pushes", sum(pushes))
            client.log_metric(rid, "final/grasps", sum(grasps))
            client.set_terminated(rid)
    bad = client.create_run(exp, tags={"method": "sac_shaping", "seed": "0"}).info.run_id
    client.log_param(bad, "variant", "c3_broken")
    client.set_terminated(bad, status="FAILED")


def test_calibration_rows_from_a_store(tmp_path):
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    _store(uri)
    runs = load_runs(uri)
    t = variant_rows(runs, success_curves(uri, runs))
    assert t["variant"].tolist() == ["c2_sparse", "c10_light"]  # design order, the failed variant absent
    light = t.set_index("variant").loc["c10_light"]
    assert light["seeds"] == 2 and light["success_pct"] == pytest.approx(60.0)
    assert light["per_seed"] == "50, 70"
    assert light["push_share_pct/low"] == pytest.approx(100 * 3 / 20)
    assert light["push_share_pct"] == pytest.approx(100 * 31 / 60)
    assert light["steps_to_0.5"] == "4,000, 2,000" and light["steps_to_0.7"] == "–, 4,000"
    out = tmp_path / "out"
    assert main(["--tracking-uri", uri, "--out", str(out)]) == 0
    md = (out / "calibration.md").read_text()
    assert "| c10_light | 2 | 60.0 ±" in md and "c3_broken" not in md
    assert {"calibration.csv", "calibration_runs.csv", "calibration_curves.png"} <= {p.name for p in out.iterdir()}


@pytest.mark.parametrize("variant", VARIANTS)
def test_every_calibration_variant_composes_and_names_its_run(variant):
    cfg = compose_train([f"calib={variant}", "budget=calib"])
    assert cfg.variant == variant and cfg.run_name.startswith(f"calib_{variant}__seed")
    assert cfg.env.action.frame in ("world", "target") and cfg.budget.name == "calib"
    assert cfg.algo.gamma in (0.9, 0.95)  # every variant says which discount it ran with
    assert (cfg.guidance.t_guide == 0) == (cfg.method in ("sac_shaping", "sac_sparse", "sac_goal_shaping"))
