"""The Table I builder on a synthetic MLflow store, against hand-computed means and intervals."""

import math
from pathlib import Path

import pytest

from prompted_explore.analysis.table import load_runs, mean_ci, paper_reference, table_one, write_table


def test_mean_ci_by_hand():
    m, h, n = mean_ci([0.8, 0.9, 1.0])
    assert (m, n) == (pytest.approx(0.9), 3)
    assert h == pytest.approx(4.302652729911275 * 0.1 / math.sqrt(3))  # t(0.975, 2) * sd / sqrt(n)
    m1, h1, n1 = mean_ci([0.5])
    assert m1 == 0.5 and math.isnan(h1) and n1 == 1
    assert mean_ci([])[2] == 0
    assert mean_ci([0.2, float("nan"), 0.4])[2] == 2


@pytest.fixture()
def store(tmp_path):
    import mlflow

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    exp = client.create_experiment("prompted-explore")
    data = {"llm_sac_shaping": [(0.9, 2.5), (0.8, 3.0), (1.0, 2.0)], "sac_shaping": [(0.6, 3.5), (0.7, 3.0)]}
    for method, results in data.items():
        for seed, (succ, steps) in enumerate(results):
            run = client.create_run(exp, tags={"method": method, "seed": str(seed)})
            client.log_metric(run.info.run_id, "final/success_rate", succ)
            client.log_metric(run.info.run_id, "final/avg_steps", steps)
            client.log_metric(run.info.run_id, "final/success_rate/high", succ - 0.1)
            client.set_terminated(run.info.run_id)
    failed = client.create_run(exp, tags={"method": "sac_shaping", "seed": "9"})
    client.log_metric(failed.info.run_id, "final/success_rate", 0.0)
    client.set_terminated(failed.info.run_id, status="FAILED")  # failed runs never enter the table
    parent = client.create_run(exp, tags={"sweep": "true"})
    client.set_terminated(parent.info.run_id)
    return uri


def test_table_from_store(store, tmp_path):
    t = table_one(load_runs(store)).set_index("key")
    llm = t.loc["llm_sac_shaping"]
    assert llm["seeds"] == 3
    assert llm["success_pct"] == pytest.approx(90.0)
    assert llm["success_ci95"] == pytest.approx(4.302652729911275 * 10 / math.sqrt(3))
    assert llm["avg_steps"] == pytest.approx(2.5)
    assert llm["success_pct/high"] == pytest.approx(80.0)
    assert llm["paper_success_pct"] == 89.5 and llm["paper_avg_steps"] == 2.66
    sac = t.loc["sac_shaping"]
    assert sac["seeds"] == 2 and sac["success_pct"] == pytest.approx(65.0)
    assert sac["success_ci95"] == pytest.approx(12.706204736174707 * math.sqrt(50) / math.sqrt(2))
    assert t.loc["llm_sac_ppo_gate"]["seeds"] == 0  # no runs yet: shown, not invented
    paths = write_table(t.reset_index(), tmp_path / "out")
    md = Path(paths["md"]).read_text()
    assert "90.0 ± 24.8" in md and "89.5" in md and "| 0 |" in md
    assert all(line.count("|") == 10 for line in md.splitlines())  # every row has all nine columns
    assert "\\begin{tabular}" in Path(paths["tex"]).read_text()


def test_paper_reference_matches_shared_copy():
    shared = Path(__file__).resolve().parents[2] / "shared" / "paper" / "reference.yaml"
    if not shared.exists():
        pytest.skip("shared/paper/reference.yaml is not beside this checkout")
    import yaml

    assert paper_reference() == yaml.safe_load(shared.read_text())


def test_reproduce_runs_only_what_is_missing(tmp_path, monkeypatch):
    from prompted_explore.analysis import reproduce

    monkeypatch.setitem(reproduce.PROFILES, "tiny", {"budget": "quick", "seeds": [0], "methods": ["sac_shaping"], "extra": []})
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    tiny = ["budget.total_steps=100", "budget.eval_every=0", "budget.final_eval_episodes=2", "budget.checkpoint_every=0",
            "algo.learning_starts=50", "algo.batch_size=16", "logger.gif=false", f"hydra.sweep.dir={tmp_path}/sweep"]
    launched = []
    real_launch = reproduce.launch
    monkeypatch.setattr(reproduce, "launch", lambda missing, *a: (launched.append(list(missing)), real_launch(missing, *a)))
    out = tmp_path / "results"
    assert reproduce.main(["--profile", "tiny", "--tracking-uri", uri, "--out", str(out), "--n-jobs", "1", *tiny]) == 0
    assert launched == [[("sac_shaping", 0)]]
    assert (out / "table1.md").exists() and (out / "runs.csv").exists() and (out / "meta.json").exists()
    # a second invocation finds the run by its config hash and launches nothing
    assert reproduce.main(["--profile", "tiny", "--tracking-uri", uri, "--out", str(out), "--n-jobs", "1", *tiny]) == 0
    assert launched == [[("sac_shaping", 0)]]
    assert "| SAC + reward shaping (no LLM) | 1 |" in (out / "table1.md").read_text()
