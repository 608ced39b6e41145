"""Run records against a real MLflow store: a record reads back as the frame ``mlflow.search_runs`` gives and the
histories ``get_metric_history`` gives, the tables built from records equal the tables built from the store,
records load into a fresh store (make mlflow-ui RECORDS=...) and export again unchanged, and bad input is refused
by name."""

from __future__ import annotations

import json

import pandas as pd
import pytest

import fixture_store
from prompted_explore.tracking import run_records as rr


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    uri = f"sqlite:///{tmp_path_factory.mktemp('store') / 'mlflow.db'}"
    fixture_store.build(uri)
    return uri


@pytest.fixture(scope="module")
def records(store, tmp_path_factory):
    folder = tmp_path_factory.mktemp("records")
    rr.export_runs(store, folder)
    return folder


def test_export_keeps_finished_runs_and_skips_sweep_parents(records):
    files = sorted(records.glob("*.json"))
    n = sum(len(s) for s in fixture_store.RUNS.values()) + len(fixture_store.WINDOW)
    assert len(files) == n  # the FAILED run and the sweep parent are not exported
    record = rr.read_record(files[0])
    assert record["schema"] == rr.SCHEMA and record["status"] == "FINISHED"
    assert "eval/success_rate" in record["history"] and "final/success_rate" not in record["history"]


def test_records_read_back_as_search_runs_frames_them(store, records):
    import mlflow

    mlflow.set_tracking_uri(store)
    want = mlflow.search_runs(experiment_names=["prompted-explore"], filter_string="attributes.status = 'FINISHED'")
    want = want[want.get("tags.sweep") != "true"].sort_values("run_id").reset_index(drop=True)
    got = rr.source_frame(records).sort_values("run_id").reset_index(drop=True)
    cols = [c for c in want.columns if c.startswith(("metrics.", "params.", "tags.")) and not c.startswith("tags.mlflow.") and c != "tags.sweep"]  # the parent's only tag
    assert set(cols) <= set(got.columns)
    pd.testing.assert_frame_equal(got[["run_id", "status", *cols]], want[["run_id", "status", *cols]], check_dtype=False)
    assert (got["start_time"] == want["start_time"]).all()


def test_record_histories_equal_the_stores(store, records):
    from mlflow.tracking import MlflowClient

    client = MlflowClient(tracking_uri=store)
    history = rr.source_history(records)
    for path in sorted(records.glob("*.json")):
        run_id = rr.read_record(path)["run_id"]
        want = [(int(m.step), float(m.value)) for m in client.get_metric_history(run_id, "eval/success_rate")]
        assert history(run_id, "eval/success_rate") == want and want
    with pytest.raises(rr.RecordError, match="keeps only the last value"):
        history(run_id, "final/success_rate")


def test_table_one_from_records_equals_table_one_from_the_store(store, records):
    from prompted_explore.analysis.curves import success_curves
    from prompted_explore.analysis.table import load_runs, table_one

    from_store, from_records = load_runs(store), load_runs(records)
    assert table_one(from_store).to_csv() == table_one(from_records).to_csv()
    curves_store = success_curves(store, from_store).sort_values(["run_id", "step"]).reset_index(drop=True)
    curves_records = success_curves(records, from_records).sort_values(["run_id", "step"]).reset_index(drop=True)
    pd.testing.assert_frame_equal(curves_store, curves_records)


def test_records_load_into_a_fresh_store_and_export_again_unchanged(records, tmp_path):
    uri = f"sqlite:///{tmp_path / 'ui.db'}"
    loaded = rr.load_records(records)
    assert rr.import_records(loaded, uri) == len(loaded)
    assert rr.import_records(loaded, uri) == 0  # a second load adds nothing
    again = {r["tags"][rr.SOURCE_TAG]: r for r in (rr.read_record(p) for p in rr.export_runs(uri, tmp_path / "again"))}
    for record in loaded:
        back = again[record["run_id"]]
        assert back["params"] == record["params"] and back["metrics"] == record["metrics"]
        assert back["history"] == record["history"]
        assert (back["start_time"], back["end_time"], back["status"]) == (record["start_time"], record["end_time"], "FINISHED")
        tags = {k: v for k, v in back["tags"].items() if k != rr.SOURCE_TAG}
        assert {k: v for k, v in tags.items() if not k.startswith("mlflow.")} == \
            {k: v for k, v in record["tags"].items() if not k.startswith("mlflow.")}


def test_machine_paths_are_scrubbed():
    assert rr.scrub("/srv/checkout/experiments/scenes") == "experiments/scenes"
    assert rr.scrub("sqlite:////srv/store/mlflow.db") == rr.MACHINE_PATH
    assert rr.scrub("/opt/cache/x") == rr.MACHINE_PATH
    assert rr.scrub("llm_sac_shaping") == "llm_sac_shaping"


def test_bad_records_and_manifests_are_refused_by_name(records, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"schema": "something/else"}))
    with pytest.raises(rr.RecordError, match="not a run record of schema"):
        rr.read_record(bad)
    bad.write_text("{not json")
    with pytest.raises(rr.RecordError, match="not a readable run record"):
        rr.read_record(bad)
    partial = tmp_path / "partial.json"
    partial.write_text(json.dumps({"schema": rr.SCHEMA, "run_id": "x"}))
    with pytest.raises(rr.RecordError, match="lacks status"):
        rr.read_record(partial)
    manifest = tmp_path / "records.txt"
    first = rr.read_record(sorted(records.glob("*.json"))[0])["run_id"]
    manifest.write_text(f"# a comment\n{first}  # kept\nnot-a-run-id\n")
    with pytest.raises(rr.RecordError, match="1 run\\(s\\) without a record.*not-a-run-id"):
        rr.load_records(manifest, pool=records)
    manifest.write_text(f"{first}\n")
    assert [r["run_id"] for r in rr.load_records(manifest, pool=records)] == [first]
    with pytest.raises(FileNotFoundError, match="no run records at"):
        rr.load_records(tmp_path / "nowhere.txt")


def test_make_record_keeps_a_finished_run_in_one_commit(store, tmp_path, monkeypatch):
    """``make record``: export the run's record and commit it, nothing else (a file staged before stays out)."""
    import subprocess

    repo = tmp_path / "repo"
    repo.mkdir()
    git = lambda *a: subprocess.run(["git", *a], cwd=repo, check=True, capture_output=True, text=True).stdout  # noqa: E731
    git("init", "-q")
    git("config", "user.email", "t@example.org")
    git("config", "user.name", "t")
    (repo / "other.txt").write_text("staged, not a record")
    git("add", "other.txt")
    monkeypatch.chdir(repo)
    from mlflow.tracking import MlflowClient

    client = MlflowClient(tracking_uri=store)
    exp = client.get_experiment_by_name("prompted-explore")
    run_id = client.search_runs([exp.experiment_id], "attributes.status = 'FINISHED' and tags.method = 'sac_shaping'",
                                max_results=1)[0].info.run_id
    rr.main(["export", "--tracking-uri", store, "--run-id", run_id, "--out", str(repo / "records"), "--commit"])
    assert git("log", "--format=%s").startswith("run records: 1 run(s)")
    assert git("show", "--name-only", "--format=").split() == [f"records/{p.name}" for p in (repo / "records").glob("*.json")]
    assert "other.txt" in git("diff", "--cached", "--name-only")
    failed = client.search_runs([exp.experiment_id], "attributes.status = 'FAILED'", max_results=1)[0].info.run_id
    with pytest.raises(rr.RecordError, match=f"only finished runs.*{failed} \\(FAILED\\)"):
        rr.export_runs(store, repo / "records", run_ids=[failed])


def test_compare_finds_every_logged_difference_but_the_wall_clock(records, tmp_path, capsys):
    """``run_records compare``: a record equals itself (wall-clock figures changed, NaN against NaN), and a
    changed final value, a changed history point and a missing metric are each named; the CLI exits 1 on any."""
    import copy
    import math

    path = sorted(records.glob("*.json"))[0]
    a = rr.read_record(path)
    b = copy.deepcopy(a)
    b["metrics"]["time/fps"] = a["metrics"].get("time/fps", 0.0) + 1.0
    b["history"]["perf/steps_per_s"] = [[0, -1.0]]
    a["metrics"]["final/avg_steps"] = b["metrics"]["final/avg_steps"] = math.nan
    diffs, compared = rr.record_differences(a, b)
    assert diffs == [] and compared >= len(a["history"]) > 0
    step, value = b["history"]["eval/success_rate"][1]
    b["history"]["eval/success_rate"][1] = [step, value + 0.01]
    b["metrics"]["final/success_rate"] += 0.01
    gone = next(k for k in sorted(b["metrics"]) if k < "final/success_rate" and not k.startswith(rr.WALL_CLOCK))
    del b["metrics"][gone]
    diffs, _ = rr.record_differences(a, b)
    assert [d.split(":")[0] for d in diffs] == [f"metrics {gone}", "metrics final/success_rate", "history eval/success_rate"]
    assert "from point 1" in diffs[-1]
    second = tmp_path / "b.json"
    second.write_text(json.dumps(b))
    with pytest.raises(SystemExit) as out:
        rr.main(["compare", str(path), str(second)])
    assert out.value.code == 1 and "final/success_rate" in capsys.readouterr().out
    with pytest.raises(SystemExit) as out:
        rr.main(["compare", str(path), str(path)])
    assert out.value.code == 0 and capsys.readouterr().out.startswith("equal: ")
