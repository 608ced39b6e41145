"""The Table I builder on a synthetic MLflow store, against hand-computed means and intervals."""

import json
import math
from pathlib import Path

import pandas as pd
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
            client.log_param(run.info.run_id, "budget.name", "paper")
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
    assert all(line.count("|") == 11 for line in md.splitlines())  # every row has all ten columns
    assert "\\begin{tabular}" in Path(paths["tex"]).read_text()
    assert "| method | budget | seeds |" in md and "| LLM+SAC + reward shaping | paper | 3 |" in md


def test_runs_of_another_budget_get_their_own_rows(store):
    """A quick run of a method is not averaged into its paper cell (issue: tables grouped by method only)."""
    import mlflow

    client = mlflow.tracking.MlflowClient(tracking_uri=store)
    exp = client.get_experiment_by_name("prompted-explore").experiment_id
    run = client.create_run(exp, tags={"method": "llm_sac_shaping", "seed": "0"})
    client.log_param(run.info.run_id, "budget.name", "quick")
    client.log_metric(run.info.run_id, "final/success_rate", 0.1)
    client.set_terminated(run.info.run_id)
    t = table_one(load_runs(store)).set_index(["key", "budget"])
    assert t.loc[("llm_sac_shaping", "paper")]["success_pct"] == pytest.approx(90.0)
    assert t.loc[("llm_sac_shaping", "paper")]["seeds"] == 3
    assert t.loc[("llm_sac_shaping", "quick")]["seeds"] == 1
    assert t.loc[("llm_sac_shaping", "quick")]["success_pct"] == pytest.approx(10.0)
    assert t.loc[("sac_shaping", "quick")]["seeds"] == 0


def test_a_cell_on_fewer_seeds_says_so(tmp_path):
    import mlflow

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    exp = client.create_experiment("prompted-explore")
    for seed, (succ, steps) in enumerate([(0.0, None), (0.2, 2.0)]):  # seed 0: no success, so no avg steps
        run = client.create_run(exp, tags={"method": "llm_sac_ppo_gate", "seed": str(seed)})
        client.log_metric(run.info.run_id, "final/success_rate", succ)
        if steps is not None:
            client.log_metric(run.info.run_id, "final/avg_steps", steps)
        client.set_terminated(run.info.run_id)
    t = table_one(load_runs(uri)).set_index("key")
    gate = t.loc["llm_sac_ppo_gate"]
    assert gate["seeds"] == 2 and gate["avg_steps_seeds"] == 1 and gate["avg_steps"] == pytest.approx(2.0)
    assert gate["success_pct"] == pytest.approx(10.0)
    md = Path(write_table(t.reset_index(), tmp_path / "out")["md"]).read_text()
    assert "| 2.00 (1 of 2 seeds) |" in md
    assert "seeds)" not in md.split("LLM+SAC + reward shaping")[1].splitlines()[0]  # full cells carry no note


def test_paper_reference_matches_shared_copy():
    shared = Path(__file__).resolve().parents[2] / "shared" / "paper" / "reference.yaml"
    if not shared.exists():
        pytest.skip("shared/paper/reference.yaml is not beside this checkout")
    import yaml

    assert paper_reference() == yaml.safe_load(shared.read_text())


@pytest.fixture()
def fixture_store(tmp_path):
    from fixture_store import build

    uri = f"sqlite:///{tmp_path}/fixture.db"
    build(uri)
    return uri


def test_curves_and_steps_to_threshold_by_hand(fixture_store, tmp_path):
    from prompted_explore.analysis.curves import curve_summary, plot_time_to_success, steps_to_threshold, success_curves
    from prompted_explore.analysis.table import at_default_window

    runs = at_default_window(load_runs(fixture_store))
    assert sorted(runs["tags.method"]) == ["heuristic_sac_shaping", *["llm_sac_shaping"] * 3, *["sac_shaping"] * 2]
    curves = success_curves(fixture_store, runs)
    s = curve_summary(curves).set_index(["method", "step"])
    llm = s.loc[("llm_sac_shaping", 1000)]
    assert llm["n"] == 3 and llm["mean"] == pytest.approx(0.7)
    assert llm["ci95"] == pytest.approx(4.302652729911275 * 0.1 / math.sqrt(3))
    reach = steps_to_threshold(curves, 0.7).groupby("method")["steps"]
    assert reach.mean()["llm_sac_shaping"] == pytest.approx((1000 + 1500 + 1000) / 3)
    assert reach.count()["sac_shaping"] == 1  # seed 0 never got to 0.7
    paths = plot_time_to_success(curves, tmp_path / "fig")
    for p in paths.values():
        assert p.stat().st_size > 1000
    assert Path(paths["png"]).read_bytes()[:4] == b"\x89PNG" and Path(paths["pdf"]).read_bytes()[:4] == b"%PDF"


def test_sustained_steps_to_threshold_and_area_by_hand():
    """A single lucky evaluation does not set the sustained crossing; the area is the mean success."""
    from prompted_explore.analysis.curves import area_under_curve, sustained_steps_to_threshold
    from prompted_explore.campaign.reproduce import curve_columns

    rows = [("lucky", s, v) for s, v in [(0, 0.0), (1000, 0.8), (2000, 0.5), (3000, 0.7), (4000, 0.7), (5000, 0.8)]]
    rows += [("never", s, v) for s, v in [(0, 0.0), (1000, 0.9), (2000, 0.4), (3000, 0.6)]]
    rows += [("flat", s, 0.5) for s in (0, 1000)] + [("one", 0, 1.0)]
    curves = pd.DataFrame([{"run_id": r, "method": "m", "seed": 0, "t_guide": 0, "step": s, "value": v}
                           for r, s, v in rows])
    sus = sustained_steps_to_threshold(curves, 0.7).set_index("run_id")["steps"]
    assert sus["lucky"] == 3000  # (0.7 + 0.7 + 0.8) / 3 >= 0.7; the single 0.8 at 1,000 does not count
    assert math.isnan(sus["never"]) and math.isnan(sus["one"])
    auc = area_under_curve(curves).set_index("run_id")["auc"]
    assert auc["flat"] == pytest.approx(0.5) and math.isnan(auc["one"])
    assert auc["never"] == pytest.approx((0.45 + 0.65 + 0.5) * 1000 / 3000)
    cols = curve_columns(curves).set_index("run_id")
    assert cols.loc["lucky", "curve/sustained_steps_to/0.7"] == 3000
    assert cols.loc["lucky", "curve/sustained_steps_to/0.5"] == 1000  # (0.8 + 0.5 + 0.7) / 3 >= 0.5
    assert cols.loc["flat", "curve/auc"] == pytest.approx(0.5)


def test_guidance_window_summary_by_hand(fixture_store, tmp_path):
    from prompted_explore.analysis.curves import plot_guidance_window, success_curves, window_markdown, window_summary

    runs = load_runs(fixture_store)
    w = window_summary(runs, success_curves(fixture_store, runs)).set_index("t_guide")
    assert list(w.index) == [0, 500, 1000]
    assert w.loc[0, "seeds"] == 2 and w.loc[0, "success_pct"] == pytest.approx(65.0) and w.loc[0, "reached"] == 1
    assert w.loc[500, "success_pct"] == pytest.approx(90.0) and w.loc[500, "reached"] == 3
    assert w.loc[1000, "steps_to_0.7"] == pytest.approx(1000.0) and w.loc[1000, "reached"] == 1
    assert "| LLM | 1000 | 2 | 70.0 ± 254.1 | 1000 (1/2) |" in window_markdown(w.reset_index())
    # sustained steps over every run, a run that never holds 0.7 censored at the budget (here the last eval, 1,500):
    # at T 500 one run of three holds it from 500, so the upper median is "never" and the range 500 to never
    assert w.loc[500, "sustained_steps_to_0.7"] == 500 and w.loc[500, "sustained_reached"] == 1
    assert (w.loc[500, ["sustained_steps_to_0.7_median", "sustained_steps_to_0.7_min", "sustained_steps_to_0.7_max"]]
            .tolist() == [1500, 500, 1500])
    assert "| 500 (1/3) | never (500–never) |" in window_markdown(w.reset_index())
    assert "| never (0/2) | never |" in window_markdown(w.reset_index())
    assert set(w["guide"]) == {"LLM"}
    # two guides: the unguided runs are each guide's T_guide = 0, the guides' own runs stay apart
    both = window_summary(runs, success_curves(fixture_store, runs), guides=("llm_sac_shaping", "heuristic_sac_shaping"))
    zero = both[both["t_guide"] == 0].set_index("guide")
    assert set(zero.index) == {"LLM", "heuristic"} and (zero["seeds"] == 2).all()
    assert zero.loc["LLM", "success_pct"] == zero.loc["heuristic", "success_pct"] == pytest.approx(65.0)
    assert set(both[both["guide"] == "LLM"]["t_guide"]) == {0, 500, 1000}
    assert plot_guidance_window(both, tmp_path)["png"].stat().st_size > 1000


def test_ablation_table_by_hand(fixture_store, tmp_path):
    from prompted_explore.analysis.ablation import ablation_table, to_markdown, write_ablation
    from prompted_explore.analysis.curves import success_curves
    from prompted_explore.analysis.table import at_default_window

    runs = at_default_window(load_runs(fixture_store))
    t = ablation_table(runs, success_curves(fixture_store, runs)).set_index("method")
    assert t.loc["heuristic_sac_shaping", "success_pct"] == pytest.approx(75.0)
    assert t.loc["heuristic_sac_shaping", "steps_to_0.7"] == pytest.approx(1000.0)
    # 0.5, 0.75, 0.75 first reaches 0.7 at 1,000 but never holds it: (0.5 + 0.75 + 0.75) / 3 < 0.7
    assert math.isnan(t.loc["heuristic_sac_shaping", "sustained_steps_to_0.7"])
    assert t.loc["heuristic_sac_shaping", "sustained_reached"] == 0 and t.loc["sac_shaping", "sustained_reached"] == 0
    assert t.loc["llm_sac_shaping", "proposer"] == "LLM (embedded/gemma-3-270m)"
    assert t.loc["llm_sac_shaping", "llm_actions"] == pytest.approx(100.0)
    assert t.loc["random_sac_shaping", "seeds"] == 0  # not run: shown, not invented
    md = to_markdown(t.reset_index())
    assert "| sac_shaping | none | push-first | 2 | 65.0 ± 63.5 |" in md
    assert "| heuristic_sac_shaping | geometric heuristic | push-first | 1 | 75.0 | 2.80 | 1000 (1/1) | – | 100 |" in md
    assert all(line.count("|") == 10 for line in md.splitlines())
    assert write_ablation(t.reset_index(), tmp_path)["tex"].exists()


def test_grasp_bias_counts_one_run_per_seed_with_the_window_part(fixture_store):
    from prompted_explore.analysis.grasp_bias import grasp_bias_table
    from prompted_explore.campaign.reproduce import grasp_bias_at_default_window

    runs = load_runs(fixture_store)  # llm_sac_shaping: 3 runs at the default window + 2 of the window sweep
    assert grasp_bias_table(runs).set_index("method").loc["llm_sac_shaping", "seeds"] == 5
    g = grasp_bias_at_default_window(runs).set_index("method")
    assert g.loc["llm_sac_shaping", "seeds"] == 3 and g.loc["sac_shaping", "seeds"] == 2


def test_reproduce_runs_only_what_is_missing(tmp_path, monkeypatch):
    from prompted_explore.campaign import reproduce

    monkeypatch.setitem(reproduce.PROFILES, "tiny", {"budget": "quick", "seeds": [0], "t_guide": [], "guides": [],
                                                     "methods": ["sac_shaping"]})
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    tiny = ["budget.total_steps=100", "budget.eval_every=50", "budget.eval_episodes=2", "budget.final_eval_episodes=2",
            "budget.checkpoint_every=0", "algo.learning_starts=50", "algo.batch_size=16", "logger.gif=false"]
    launched = []
    real_launch = reproduce.launch
    monkeypatch.setattr(reproduce, "launch", lambda missing, *a: (launched.append(list(missing)), real_launch(missing, *a)))
    out = tmp_path / "results"
    args = ["--profile", "tiny", "--parts", "table", "--tracking-uri", uri, "--out", str(out), "--n-jobs", "1",
            "--runs-dir", str(tmp_path / "runs"), *tiny]
    assert reproduce.main(args) == 0
    assert launched == [[("sac_shaping", 0, ())]]
    assert (tmp_path / "runs" / "quick" / "default" / "sac_shaping__seed0" / "identity.json").exists()
    for name in ("table1.md", "runs.csv", "meta.json", "summary.md", "time_to_success.png", "time_to_success.pdf"):
        assert (out / name).exists(), name
    # a second invocation finds the run by its config hash and launches nothing
    assert reproduce.main(args) == 0
    assert launched == [[("sac_shaping", 0, ())]]
    assert "| SAC + reward shaping (no LLM) | quick | 1 |" in (out / "table1.md").read_text()
    meta = json.loads((out / "meta.json").read_text())
    assert meta["launched"] == [] and meta["environment"]["version.torch"].startswith("2.")  # run_environment
    runs_csv = pd.read_csv(out / "runs.csv")
    assert runs_csv["curve/auc"].between(0, 1).all() and "curve/sustained_steps_to/0.7" in runs_csv
    from prompted_explore.core.cpu_pin import numeric_domain

    assert runs_csv["numeric_domain"].tolist() == [numeric_domain()]  # the run made here, tagged with its domain
    assert f"| sac_shaping | {numeric_domain()} | 1 |" in (out / "summary.md").read_text()
    # --record keeps the campaign's runs as records and names them; the tables rebuilt from them are the same
    (out / "records").mkdir()
    assert reproduce.main([*args, "--build-only", "--record"]) == 0
    assert len(list((out / "records").glob("*.json"))) == 1
    again = tmp_path / "from_records"
    assert reproduce.main(["--profile", "tiny", "--parts", "table", "--records", str(out / "records.txt"),
                           "--out", str(again), *tiny]) == 0
    for name in ("table1.md", "table1.csv", "runs.csv", "summary.md"):
        assert (again / name).read_bytes() == (out / name).read_bytes(), name
    # a fresh clone's empty store: the folder's kept runs are loaded and count as done, nothing is relaunched, and
    # keeping them again names the original run under its own id without a second record
    first_id = str(runs_csv["run_id"].iloc[0])
    fresh = [a if not a.startswith("sqlite:") else f"sqlite:///{tmp_path}/fresh.db" for a in args]
    assert reproduce.main(fresh) == 0
    assert launched == [[("sac_shaping", 0, ())]]
    assert reproduce.main([*fresh, "--build-only", "--record"]) == 0
    assert len(list((out / "records").glob("*.json"))) == 1
    from prompted_explore.tracking.run_records import manifest_ids

    assert manifest_ids(out / "records.txt") == [first_id]


def test_reproduce_plans_every_part():
    from prompted_explore.campaign.reproduce import PROFILES, planned_jobs

    jobs = planned_jobs(PROFILES["paper"], ["table", "ablation", "window"])
    assert len(jobs["table"]) == 15 and len(jobs["ablation"]) == 35  # 7 methods: geometry_sac_shaping too
    for guide in ("llm_sac_shaping", "heuristic_sac_shaping"):  # both guides over the sweep file's windows
        assert {o for m, s, o in jobs["window"] if m == guide and s == 4} == {
            (), *((f"guidance.t_guide={t}",) for t in (1000, 2500, 10000, 20000))}
    distinct = {j for js in jobs.values() for j in js}
    assert len(distinct) == 15 + 5 * 5 + 2 * 4 * 5  # shared runs are planned once


def test_the_grids_are_the_sweep_files():
    """reproduce plans from conf/sweep/ (experiments.grids): Table I's methods are the table's rows, the window
    study's seeds are Table I's, and its windows are the sweep file's without 0 and the default."""
    from prompted_explore.analysis.table import TABLE_I
    from prompted_explore.campaign.grids import paper_seeds, sweep_params, table_methods, window_t_guides

    assert set(table_methods()) == set(TABLE_I)
    window = sweep_params("t_guide_seeds")
    assert [int(s) for s in window["seed"]] == paper_seeds() == [0, 1, 2, 3, 4]
    assert window["guidance.t_guide"] == ["0", "1000", "2500", "5000", "10000", "20000"]
    assert window_t_guides("paper") == [1000, 2500, 10000, 20000] and window_t_guides("quick") == [1000, 2500, 5000, 10000, 20000]


def test_the_gate_is_launched_after_the_run_whose_llm_answers_it_reuses(monkeypatch):
    from prompted_explore.campaign import reproduce

    assert reproduce.launch_order(["llm_sac_ppo_gate", "sac_shaping"]) == ["llm_sac_ppo_gate", "sac_shaping"]
    commands = []
    monkeypatch.setattr(reproduce.subprocess, "run", lambda cmd, **kw: commands.append(cmd))
    missing = [(m, s, ()) for m in ("llm_sac_shaping", "llm_sac_ppo_gate", "sac_shaping") for s in (1, 2)]
    reproduce.launch(missing, reproduce.PROFILES["paper"], [], "sqlite:///x.db", 2)
    assert len(commands) == 1
    assert "experiment=llm_sac_shaping,sac_shaping,llm_sac_ppo_gate" in commands[0] and "seed=1,2" in commands[0]


def test_unguided_runs_stay_at_the_default_window_whatever_their_guidance_name_reads():
    """conf/guidance/off.yaml's `name: off` is YAML for False: real sac_shaping runs carry the param
    "False"; they are unguided (t_guide 0) and belong in Table I."""
    import pandas as pd

    from prompted_explore.analysis.table import at_default_window

    runs = pd.DataFrame({"tags.method": ["sac_shaping", "sac_shaping", "llm_sac_shaping", "llm_sac_shaping"],
                         "params.guidance.name": ["False", "off", "window", "window"],
                         "params.guidance.t_guide": ["0", "0", "500", "1000"], "params.budget.t_guide": ["500"] * 4})
    assert list(at_default_window(runs).index) == [0, 1, 2]  # the other window (1000) is the only one dropped


def test_grasp_bias_table_by_hand(tmp_path):
    """Push share per level = pushes / (pushes + grasps) of the final evaluation, averaged over seeds;
    runs of another budget or commit are left out when asked."""
    import mlflow

    from prompted_explore.analysis.grasp_bias import grasp_bias_table, select_runs, to_markdown

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    exp = client.create_experiment("prompted-explore")
    # (method, seed, commit, budget, pushes/grasps overall, high, low, success high)
    data = [("sac_sparse", 0, "abc1", "paper", (10, 90), (8, 32), (0, 20), 0.25),
            ("sac_sparse", 1, "abc1", "paper", (30, 70), (20, 20), (2, 18), 0.75),
            ("sac_shaping", 0, "abc1", "paper", (50, 50), (30, 10), (5, 15), 0.5),
            ("sac_shaping", 1, "zzz9", "paper", (0, 100), (0, 40), (0, 20), 0.0),  # another commit
            ("sac_sparse", 2, "abc1", "quick", (100, 0), (40, 0), (20, 0), 0.0)]  # another budget
    for i, (method, seed, commit, budget, (p, g), (ph, gh), (pl, gl), sh) in enumerate(data):
        run = client.create_run(exp, tags={"method": method, "seed": str(seed), "git_commit": commit + "0" * 36,
                                           "config_hash": f"h{i}"})
        client.log_param(run.info.run_id, "budget.name", budget)
        for key, value in {"final/pushes": p, "final/grasps": g, "final/pushes/high": ph, "final/grasps/high": gh,
                           "final/pushes/low": pl, "final/grasps/low": gl, "final/success_rate": 0.5,
                           "final/success_rate/high": sh}.items():
            client.log_metric(run.info.run_id, key, value)
        client.set_terminated(run.info.run_id)
    runs = select_runs(load_runs(uri), "paper", "abc1")
    t = grasp_bias_table(runs).set_index("method")
    assert list(t.index) == ["sac_sparse", "sac_shaping"] and t.loc["sac_sparse", "seeds"] == 2
    assert t.loc["sac_sparse", "push_pct_all"] == pytest.approx(20.0)  # (10 % + 30 %) / 2
    assert t.loc["sac_sparse", "push_pct_high"] == pytest.approx(35.0)  # (20 % + 50 %) / 2
    assert t.loc["sac_sparse", "push_pct_low"] == pytest.approx(5.0)  # (0 % + 10 %) / 2
    assert t.loc["sac_sparse", "success_pct_high"] == pytest.approx(50.0)
    assert t.loc["sac_shaping", "push_pct_high"] == pytest.approx(75.0) and t.loc["sac_shaping", "seeds"] == 1
    assert math.isnan(t.loc["sac_sparse", "push_pct_medium"])  # not logged: not invented
    md = to_markdown(t.reset_index())
    assert "| sac_sparse | 2 | 20.0 ± " in md and "| sac_shaping | 1 | 50.0 | 25.0 | – | 75.0 |" in md
    # the same runs from exported runs.csv files give the same table (the files are the selection)
    from prompted_explore.analysis.grasp_bias import main as grasp_bias_main

    runs.iloc[:1].to_csv(tmp_path / "a.csv", index=False)
    runs.iloc[1:].to_csv(tmp_path / "b.csv", index=False)
    assert grasp_bias_main(["--runs-csv", str(tmp_path / "a.csv"), str(tmp_path / "b.csv"), "--out", str(tmp_path)]) == 0
    assert (tmp_path / "grasp_bias.md").read_text().strip() == md.strip()


def test_table_from_runs_csv_files_equals_the_table_from_their_store(store, tmp_path):
    """Seeds exported from different stores combine into one table; the same run twice is refused."""
    import pandas as pd

    from prompted_explore.analysis.table import main as table_main
    from prompted_explore.analysis.table import runs_from_csv

    runs = load_runs(store)
    seed = runs["tags.seed"].astype(int)
    first, second = tmp_path / "a.csv", tmp_path / "b.csv"
    runs[seed == 0].to_csv(first, index=False)
    runs[seed != 0].to_csv(second, index=False)
    cols = ["key", "seeds", "success_pct", "success_ci95", "avg_steps", "success_pct/high"]
    from_csv = table_one(runs_from_csv([first, second]))[cols]
    pd.testing.assert_frame_equal(from_csv, table_one(runs)[cols])
    assert from_csv.set_index("key").loc["llm_sac_shaping", "seeds"] == 3
    assert table_main(["--runs-csv", str(first), str(second), "--out", str(tmp_path / "out")]) == 0
    assert "| LLM+SAC + reward shaping | paper | 3 | 90.0 ± 24.8 |" in (tmp_path / "out" / "table1.md").read_text()
    with pytest.raises(SystemExit, match="llm_sac_shaping seed 0"):
        runs_from_csv([first, first])
    runs[["run_id"]].to_csv(tmp_path / "bad.csv", index=False)
    with pytest.raises(SystemExit, match="lacks tags.method"):
        runs_from_csv([tmp_path / "bad.csv"])


def test_fig3_draws_the_gate_from_its_fork_and_the_reference_policies_as_lines(monkeypatch, tmp_path):
    from prompted_explore.analysis import curves as curves_mod

    rows = [{"run_id": f"{m}{s}", "method": m, "seed": s, "t_guide": 5000, "step": step, "value": v}
            for m in ("llm_sac_shaping", "llm_sac_ppo_gate") for s in (0, 1)
            for step, v in ((1000, 0.4), (20000, 0.8), (21000, 0.8), (30000, 0.85))]
    drawn = {}

    def keep(fig, out, stem):
        ax = fig.axes[0]
        drawn.update({ln.get_label(): (min(ln.get_xdata()), list(ln.get_ydata())) for ln in ax.get_lines()})
        return {}

    monkeypatch.setattr(curves_mod, "_save", keep)
    curves_mod.plot_time_to_success(pd.DataFrame(rows), tmp_path, starts={"llm_sac_ppo_gate": 21000},
                                    references={"heuristic policy (no learning)": 0.877,
                                                "random valid primitive (no learning)": 0.183})
    gate = next(k for k in drawn if k.startswith("LLM+SAC + PPO gate"))
    assert "from its fork at 21,000" in gate and drawn[gate][0] == 21000
    llm = next(k for k in drawn if k.startswith("LLM+SAC + reward"))
    assert drawn[llm][0] == 1000
    # the legend's steps are the sustained crossing (0.8, 0.8, 0.85 from 20,000), not the first evaluation at 0.7
    assert "sustained 0.7: median 20,000 steps (2/2 runs reached it)" in llm
    assert drawn["heuristic policy (no learning): 0.877"][1] == [0.877, 0.877]
    assert drawn["random valid primitive (no learning): 0.183"][1] == [0.183, 0.183]


def test_reach_label_gives_the_median_over_every_run_and_how_many_reached_it():
    """A legend over partly censored runs: the median counts a run that never held the threshold as later than
    any that did (so 2 of 5 give no median), never a mean over the lucky ones."""
    from prompted_explore.analysis.curves import _reach_label

    nan = float("nan")
    assert _reach_label(pd.DataFrame({"steps": [4000, 6000, 5000, 9000, nan]})) == "median 6,000 steps (4/5 runs reached it)"
    assert _reach_label(pd.DataFrame({"steps": [19000, 20000, nan, nan, nan]})) == "median not reached (2/5 runs reached it)"
    assert _reach_label(pd.DataFrame({"steps": [4000, 6000]})) == "median 5,000 steps (2/2 runs reached it)"
    assert _reach_label(pd.DataFrame({"steps": [nan, nan]})) == "never reached (0/2 runs)"


def test_reference_rows_join_table_one(tmp_path):
    from prompted_explore.analysis.table import REFERENCE_POLICIES, TABLE_I, reference_runs
    from prompted_explore.campaign import reproduce

    pd.DataFrame({"policy": ["heuristic"] * 3 + ["random"], "seed": [0, 1, 7, 0], "episodes": 236,
                  "final/success_rate": [0.8, 0.9, 0.1, 0.2], "final/avg_steps": [1.5, 1.7, 1.0, 5.0]}
                 ).to_csv(tmp_path / "ref.csv", index=False)
    refs = reference_runs(tmp_path / "ref.csv", "paper", [0, 1])
    assert sorted(refs["tags.method"]) == ["heuristic_policy", "heuristic_policy", "random_policy"]  # seed 7 left out
    t = table_one(refs, {**TABLE_I, **REFERENCE_POLICIES}).set_index("key")
    assert t.loc["heuristic_policy", "seeds"] == 2 and t.loc["heuristic_policy", "success_pct"] == pytest.approx(85.0)
    assert t.loc["llm_sac_shaping", "seeds"] == 0
    paper = {"budget": "paper", "seeds": [0, 1]}
    assert reproduce.references_for("auto", paper, ["eval_set=heldout"]) is None  # measured on the tuned set only
    assert reproduce.references_for("auto", {"budget": "quick", "seeds": [0]}, []) is None
    assert reproduce.references_for("none", paper, []) is None
    assert len(reproduce.references_for(str(tmp_path / "ref.csv"), paper, [])) == 3
    assert reproduce._reference_lines(refs) == {"heuristic policy (no learning)": pytest.approx(0.85),
                                                "random valid primitive (no learning)": pytest.approx(0.2)}
    assert reproduce._reference_lines(None) == {}


def test_the_gate_forks_where_its_low_level_phase_ends():
    from prompted_explore.campaign.reproduce import gate_fork_steps

    runs = pd.DataFrame({"tags.method": ["llm_sac_ppo_gate", "sac_shaping"], "params.gate.low_level_fraction": ["0.7", None],
                         "params.budget.total_steps": ["30000", "30000"]})
    assert gate_fork_steps(runs) == {"llm_sac_ppo_gate": 21000.0}
    assert gate_fork_steps(runs[runs["tags.method"] == "sac_shaping"]) == {}


def test_an_embedded_llm_run_of_another_llama_build_is_neither_done_nor_shown(tmp_path):
    """A real store: an LLM-guided run tagged with this install's llama build counts; the same config made on the
    earlier build (LLAMAFILE/REPACK on, or no feature tag: before the tag existed) is relaunched and left out of the
    tables; runs that never asked the embedded model count whatever their build; --llm-build any counts all."""
    import mlflow

    from prompted_explore.campaign import llm_build, reproduce

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    mlflow.set_tracking_uri(uri)
    exp = mlflow.create_experiment("prompted-explore")
    build = llm_build.this_build()
    old_features = build[llm_build.FEATURES_TAG].rstrip("|") + "| LLAMAFILE = 1 | REPACK = 1 |"
    llm = {"proposer.kind": "llm", "proposer.model": "embedded/gemma-3-270m", "guidance.name": "window",
           "guidance.t_guide": "5000"}
    unguided = {"proposer.kind": "llm", "proposer.model": "embedded/gemma-3-270m", "guidance.name": "False",
                "guidance.t_guide": "0"}
    heuristic = {"proposer.kind": "heuristic", "guidance.name": "window", "guidance.t_guide": "5000"}
    stored = [("new", llm, {"runtime.llama_cpu_features": build[llm_build.FEATURES_TAG]}),
              ("old", llm, {"runtime.llama_cpu_features": old_features}),
              ("untagged", llm, {}),
              ("sac", unguided, {"runtime.llama_cpu_features": old_features}),
              ("heur", heuristic, {})]
    for h, params, tags in stored:
        with mlflow.start_run(experiment_id=exp):
            mlflow.log_params(params)
            mlflow.set_tags({"method": h, "seed": "0", "config_hash": h,
                             "runtime.version.llama-cpp-python": build[llm_build.VERSION_TAG], **tags})
    planned = {(h, 0, ()): h for h, _, _ in stored}
    assert sorted(j[0] for j in reproduce.missing_runs(uri, "prompted-explore", planned)) == ["old", "untagged"]
    assert reproduce.missing_runs(uri, "prompted-explore", planned, "any") == []
    counted = reproduce.stored_runs(uri, "prompted-explore")
    assert sorted(counted["tags.method"]) == ["heur", "new", "sac"]
    other_version = {**build, llm_build.VERSION_TAG: "0.0.1"}  # same features, another llama-cpp-python release
    kept, left_out = llm_build.counted_runs(load_runs(uri, "prompted-explore"), "current", other_version)
    assert left_out == 3 and sorted(kept["tags.method"]) == ["heur", "sac"]
    with pytest.raises(ValueError, match="llm_build='newest'"):
        llm_build.counted_runs(counted, "newest")


def test_a_run_of_another_numeric_domain_counts_by_default_is_reported_and_left_out_under_current(tmp_path):
    """A real store with runs of three machines: tagged (AMD, this tag's era), an Intel run from before the tag (its
    domain follows from the pin level and the CPU model) and an AMD run from before it (ISA unrecorded). ``any``
    counts them all and domain_counts says which row mixes domains; ``current`` keeps only this domain's runs, so the
    others are relaunched; reproduce writes the domain into runs.csv and summary.md."""
    import mlflow

    from prompted_explore.campaign import numeric_domain, reproduce

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    mlflow.set_tracking_uri(uri)
    exp = mlflow.create_experiment("prompted-explore")
    stored = [("amd_tagged", "sac_shaping", {"runtime.numeric_domain": "avx2-amd-avx2", "runtime.cpu_pin": "avx2",
                                             "runtime.cpu_model": "AMD EPYC"}),
              ("intel_old", "sac_shaping", {"runtime.cpu_pin": "avx2", "runtime.cpu_model": "Intel(R) Xeon(R) Processor"}),
              ("amd_old", "heuristic_sac_shaping", {"runtime.cpu_pin": "avx2", "runtime.cpu_model": "AMD EPYC"}),
              ("unpinned", "heuristic_sac_shaping", {"runtime.cpu_pin": "off", "runtime.cpu_model": "AMD EPYC"}),
              ("prepin", "random_sac_shaping", {})]
    for h, method, tags in stored:
        with mlflow.start_run(experiment_id=exp):
            mlflow.log_metric("final/success_rate", 0.5)
            mlflow.set_tags({"method": method, "seed": "0", "config_hash": h, **tags})
    runs = load_runs(uri, "prompted-explore")
    domains = dict(zip(runs["tags.config_hash"], numeric_domain.run_domains(runs)))
    assert domains == {"amd_tagged": "avx2-amd-avx2", "intel_old": "avx2-intel", "amd_old": "avx2-amd-unrecorded-isa",
                       "unpinned": "off-AMD EPYC", "prepin": "unrecorded"}
    counts = numeric_domain.domain_counts(runs)
    assert counts[counts["method"] == "sac_shaping"]["numeric_domain"].tolist() == ["avx2-amd-avx2", "avx2-intel"]
    assert "| sac_shaping | avx2-intel | 1 |" in numeric_domain.domains_markdown(counts)
    planned = {(h, 0, ()): h for h, _, _ in stored}
    assert reproduce.missing_runs(uri, "prompted-explore", planned) == []  # any: every domain counts
    kept, left_out = numeric_domain.counted_runs(runs, "current", "avx2-intel")
    assert left_out == 4 and kept["tags.config_hash"].tolist() == ["intel_old"]
    here = numeric_domain.numeric_domain()
    missing = reproduce.missing_runs(uri, "prompted-explore", planned, numeric="current")
    assert sorted(j[0] for j in missing) == sorted(h for h, d in domains.items() if d != here)
    with pytest.raises(ValueError, match="numeric_domain='newest'"):
        numeric_domain.counted_runs(runs, "newest")
    written = reproduce.runs_table(runs, pd.DataFrame(columns=["run_id", "step", "value"]))
    assert dict(zip(written["tags.config_hash"], written["numeric_domain"])) == domains


def test_censored_sustained_steps_use_the_budget_and_the_upper_median():
    """Runs that never sustain 0.7 count at their budget; the upper median is an observed value (4 runs: the 3rd)."""
    import pandas as pd

    from prompted_explore.analysis.curves import _budget, _censored_summary

    group = pd.DataFrame({"run_id": ["a", "b"], "params.budget.total_steps": ["30000", "30000"]})
    curves = pd.DataFrame({"run_id": ["a", "b"], "step": [1000, 2000]})
    assert _budget(group, curves) == 30000
    assert _budget(group.drop(columns="params.budget.total_steps"), curves) == 2000  # no budget: the last evaluation
    steps = pd.Series([float("nan"), 3000.0, 5000.0, 4000.0])
    assert _censored_summary(steps, 30000) == {"median": 5000, "min": 3000, "max": 30000, "budget": 30000}
    assert _censored_summary(steps.iloc[:2], 30000)["median"] == 30000  # half never: the median is "never"


def test_runs_table_columns_do_not_depend_on_the_stores_column_order():
    """runs.csv's columns come identity first, then the metrics by name, whatever order MLflow hands them in (it
    varied between two builds of one store, so a rebuild that changed no number still rewrote every line)."""
    import pandas as pd

    from prompted_explore.campaign import reproduce

    every = pd.DataFrame({"metrics.final/success_rate": [0.5], "tags.seed": ["0"], "run_id": ["a"],
                          "metrics.final/avg_steps": [2.0], "tags.method": ["sac_shaping"], "tags.config_hash": ["h"],
                          "metrics.time_to_success/0.7": [3000.0], "params.other": ["dropped"]})
    curves = pd.DataFrame(columns=["run_id", "step", "value"])
    first = reproduce.runs_table(every, curves)
    second = reproduce.runs_table(every[list(reversed(every.columns))], curves)
    assert list(first.columns) == list(second.columns)
    assert list(first.columns)[:4] == ["run_id", "tags.method", "tags.seed", "tags.config_hash"]
    assert "params.other" not in first.columns
    assert first.iloc[0]["metrics.final/success_rate"] == 0.5


def test_the_wall_time_estimate_fills_the_lanes_longest_first_from_the_records():
    from prompted_explore.campaign import reproduce

    seconds = {("llm_sac_shaping", "paper"): 7200.0, ("sac_shaping", "paper"): 3600.0}
    missing = [("llm_sac_shaping", 0, ()), ("sac_shaping", 0, ()), ("sac_shaping", 1, ()), ("geometry_sac_shaping", 0, ())]
    text = reproduce.estimate_wall_time(missing, "paper", 2, seconds)
    assert text.startswith("estimated wall time: 2.0 h for 3 run(s) on 2 lane(s)")  # 2 h | 1 h + 1 h
    assert "1 run(s) without a recorded time" in text
    recorded = reproduce.record_seconds()  # the committed records: every Table I method has a time
    assert {m for m, b in recorded if b == "paper"} >= {"llm_sac_shaping", "llm_sac_ppo_gate", "sac_shaping"}
