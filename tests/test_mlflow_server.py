"""Runs on an MLflow tracking server (the multi-machine setup, docs/dashboard.md): a real ``mlflow server``
on 127.0.0.1 (SQLite backend, artifacts stored and served by the server), real training processes
logging to it over HTTP. Fast tier: a tiny real sweep (parent + two jobs) through the server (metrics,
artifacts, the table builder and reproduce, the dashboard in headless chromium) and a server that is
down at start. Slow tier: the server dropping mid-run, then ``resume=true`` once it is back."""

from __future__ import annotations

import csv
import json
import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from servers import free_port, restartable_mlflow_server

ROOT = Path(__file__).resolve().parents[1]

# the _smoke budget of test_train.py, with checkpoints (metrics reach the server at each one) and two
# evaluations per run, so the dashboard has a line to draw
T_GUIDE = 150
SMOKE = ["experiment=heuristic_sac_shaping", f"guidance.t_guide={T_GUIDE}", "budget=quick", "budget.total_steps=240",
         "budget.eval_every=120", "budget.eval_episodes=2", "budget.final_eval_episodes=2", "budget.checkpoint_every=120",
         "algo.learning_starts=60", "algo.batch_size=32"]
SWEEP = ["seed=0,1", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "logger.log_every=60", "logger.gif=true"]
# a failed HTTP call gives up after one retry (~2 s) instead of MLflow's default 7 with backoff (minutes)
SHORT_RETRIES = {"MLFLOW_HTTP_REQUEST_MAX_RETRIES": "1", "MLFLOW_HTTP_REQUEST_TIMEOUT": "10"}


def train_args(run_dir: Path, uri: str, overrides: list[str]) -> list[str]:
    return [sys.executable, "-m", "prompted_explore.train", *overrides, "logger.progress_bar=false",
            f"logger.tracking_uri={uri}", f"hydra.run.dir={run_dir}"]


def run_env() -> dict:
    return {**os.environ, "PYTHONUNBUFFERED": "1", **SHORT_RETRIES}


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """A real sweep (joblib, seeds 0 and 1, GIFs on) logged over HTTP to a tracking server, which stays
    up for the module: its parent run and its two children."""
    import mlflow

    tmp = tmp_path_factory.mktemp("served")
    with restartable_mlflow_server(tmp / "server") as server:
        args = [*train_args(tmp / "run", server.uri, ["-m", *SMOKE, *SWEEP]), f"hydra.sweep.dir={tmp}/sweep"]
        done = subprocess.run(args, cwd=tmp, env=run_env(), capture_output=True, text=True, timeout=900)
        assert done.returncode == 0, done.stderr[-3000:]
        client = mlflow.MlflowClient(tracking_uri=server.uri)
        exp = client.get_experiment_by_name("prompted-explore")
        runs = client.search_runs([exp.experiment_id])
        (parent,) = [r for r in runs if r.data.tags.get("sweep") == "true"]
        children = sorted((r for r in runs if r.data.tags.get("mlflow.parentRunId") == parent.info.run_id),
                          key=lambda r: r.data.tags["seed"])
        yield {"uri": server.uri, "folder": tmp / "server", "client": client, "exp": exp, "runs": runs,
               "parent": parent, "children": children, "tmp": tmp}


def test_a_sweep_logged_to_a_tracking_server_sends_its_metrics_and_artifacts_through_it(served, tmp_path):
    client, children = served["client"], served["children"]
    assert len(served["runs"]) == 3 and [c.data.tags["seed"] for c in children] == ["0", "1"]  # one parent, two jobs
    for child in children:
        assert child.info.status == "FINISHED" and "final/success_rate" in child.data.metrics
        assert sorted(m.step for m in client.get_metric_history(child.info.run_id, "eval/success_rate")) == [120, 240]
        assert any(k.startswith("losses/") for k in child.data.metrics)
    run = children[0]
    # artifacts go to the server (mlflow-artifacts:/), which stores them under its own artifact root
    assert run.info.artifact_uri.startswith("mlflow-artifacts:/")
    names = {a.path for a in client.list_artifacts(run.info.run_id)}
    assert {"config.yaml", "overrides.yaml", "eval_history.json", "final_eval.csv", "model.zip", "episode.gif"} <= names
    stored = {p.name for p in (served["folder"] / "artifacts").rglob("*") if run.info.run_id in str(p)}
    assert {"model.zip", "episode.gif", "config.yaml"} <= stored
    assert not list(served["tmp"].rglob("mlruns")) and not list(served["tmp"].rglob("mlartifacts"))
    # downloaded back through the server, each is usable
    got = Path(client.download_artifacts(run.info.run_id, "", str(tmp_path)))
    config = yaml.safe_load((got / "config.yaml").read_text())
    assert (config["method"], config["seed"], config["budget"]["total_steps"]) == ("heuristic_sac_shaping", 0, 240)
    assert "seed=0" in yaml.safe_load((got / "overrides.yaml").read_text())
    assert [h["step"] for h in json.loads((got / "eval_history.json").read_text())] == [120, 240]
    with (got / "final_eval.csv").open() as f:
        assert len(list(csv.DictReader(f))) == 2  # budget.final_eval_episodes
    from stable_baselines3 import SAC

    assert SAC.load(got / "model.zip", device="cpu").num_timesteps == 240
    import imageio.v2 as imageio

    assert (got / "episode.gif").read_bytes()[:4] == b"GIF8" and len(imageio.mimread(got / "episode.gif")) >= 2


def test_the_table_builder_and_reproduce_read_the_tracking_server(served, tmp_path, capsys):
    from prompted_explore.analysis import table
    from prompted_explore.campaign import reproduce

    finals = [100 * c.data.metrics["final/success_rate"] for c in served["children"]]
    runs = table.load_runs(served["uri"])
    t = table.table_one(runs, methods={"heuristic_sac_shaping": "heuristic"}).set_index("key")
    assert t.loc["heuristic_sac_shaping", "seeds"] == 2
    assert t.loc["heuristic_sac_shaping", "success_pct"] == pytest.approx(sum(finals) / 2)
    assert table.main(["--tracking-uri", served["uri"], "--out", str(tmp_path / "table")]) == 0  # the CLI, as make table
    assert (tmp_path / "table" / "table1.md").exists()
    capsys.readouterr()
    # make reproduce-table TRACKING_URI=http://...: the same overrides make the same config hashes, so the
    # server's runs are found (nothing to launch for them) and the ablation is built from them
    out = tmp_path / "reproduce"
    argv = ["--profile", "quick", "--parts", "ablation", "--seeds", "0", "1", "--tracking-uri", served["uri"],
            "--build-only", "--out", str(out), *(o for o in SMOKE if not o.startswith(("experiment=", "budget=")))]
    assert reproduce.main(argv) == 0
    plan = json.loads(capsys.readouterr().out.splitlines()[0])
    assert not [m for m in plan["missing"] if m[0] == "heuristic_sac_shaping"]
    with (out / "ablation.csv").open() as f:
        row = {r["method"]: r for r in csv.DictReader(f)}["heuristic_sac_shaping"]
    assert int(row["seeds"]) == 2 and float(row["success_pct"]) == pytest.approx(sum(finals) / 2)


def test_the_dashboard_lists_the_sweep_under_its_parent_and_compares_eval_success_rate(served, tmp_path):
    """Headless Debian chromium on the server's UI. MLflow 3.18 opens an experiment on its GenAI page
    unless told "Model training": the experiment carries MLflow's kind tag, and the link the project
    prints (runs_page_url) lands on the runs table."""
    from prompted_explore.analysis import dashboard as ui

    uri, exp_id, parent, children = served["uri"], served["exp"].experiment_id, served["parent"], served["children"]
    assert served["exp"].tags["mlflow.experimentKind"] == "custom_model_development"
    method, seed, t_guide = (ui.column_id(g, n) for g, n in ui.SWEEP_COLUMNS)
    with ui.browser_page() as page:
        try:
            assert ui.landing(page, uri, exp_id) == "runs"  # the runs table, not the GenAI overview
            assert [r["run_id"] for r in ui.table_rows(page)] == [parent.info.run_id]  # children folded under it
            ui.choose_columns(page)
            ui.expand_run(page, parent.info.run_id)
            page.locator(f"[role=row][row-id='{children[0].info.run_id}']").first.wait_for()
            rows = ui.table_rows(page)
            drawn = ui.open_metric_comparison(page, uri, exp_id, [c.info.run_id for c in children], "eval/success_rate")
        finally:
            page.screenshot(path=str(tmp_path / "dashboard.png"))  # what the browser showed last, for a failure
    assert rows[0]["run_id"] == parent.info.run_id and len(rows) == 3
    shown = {r["run_id"]: r for r in rows[1:]}  # right under the parent (indented: MLflow's nesting)
    assert set(shown) == {c.info.run_id for c in children}
    for child in children:
        row = shown[child.info.run_id]
        assert row["name"] == child.data.tags["mlflow.runName"]
        assert (row[method], row[seed], row[t_guide]) == ("heuristic_sac_shaping", child.data.tags["seed"], str(T_GUIDE))
    names = [c.data.tags["mlflow.runName"] for c in children]
    assert sorted(drawn["legend"]) == sorted(names)
    assert drawn["vertices"] == [2, 2]  # one line per child through its two evaluations
    for child in children:
        value, step = drawn["table"][child.data.tags["mlflow.runName"]].split()
        assert step == "(step=240)" and float(value) == pytest.approx(child.data.metrics["eval/success_rate"])


def test_the_screenshot_script_picks_runs_by_a_filter_when_they_are_no_sweeps_children(served):
    """experiments/dashboard_screenshot.py --filter: runs made one by one (the paper-scale runs of a queue) have
    no sweep parent; the filter finds the FINISHED ones that logged the metric."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("dashboard_screenshot", ROOT / "experiments" / "dashboard_screenshot.py")
    shot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(shot)
    exp_id, runs = shot.filtered_runs(served["uri"], served["exp"].name, "eval/success_rate",
                                      "tags.method = 'heuristic_sac_shaping'")
    assert exp_id == served["exp"].experiment_id and set(runs) == {c.info.run_id for c in served["children"]}
    with pytest.raises(SystemExit, match="no FINISHED run matches"):
        shot.filtered_runs(served["uri"], served["exp"].name, "eval/success_rate", "tags.method = 'nobody'")


def _silent_server() -> socket.socket:
    """A socket that accepts connections (the kernel's backlog) and never answers."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(8)
    return sock


def test_a_tracking_server_that_is_down_at_start_fails_at_once_naming_it(tmp_path):
    from prompted_explore.analysis.table import load_runs
    from prompted_explore.tracking.mlflow_store import TrackingServerUnreachable, check_reachable
    from prompted_explore.train import train
    from test_train import _compose

    uri = f"http://127.0.0.1:{free_port()}"  # nothing listens there
    cfg = _compose(["experiment=sac_sparse", "budget.total_steps=100"], tmp_path)
    cfg.logger.tracking_uri = uri
    with pytest.raises(TrackingServerUnreachable, match=f"{uri} does not answer"):
        train(cfg)
    assert not (tmp_path / "run").exists()  # failed before any work
    with pytest.raises(TrackingServerUnreachable, match=r"http://\*\*\*@127") as err:
        load_runs(uri.replace("//", "//alice:s3cret@"))
    assert "s3cret" not in str(err.value)  # the password never reaches the message
    with _silent_server() as sock:  # accepts, never answers: a timeout, not MLflow's minutes of retries
        with pytest.raises(TrackingServerUnreachable, match="Timeout"):
            check_reachable(f"http://127.0.0.1:{sock.getsockname()[1]}", timeout=1)


def _steps(client, run_id: str, key: str) -> list[int]:
    return sorted(m.step for m in client.get_metric_history(run_id, key))


def _wait_for_logged_eval(client, proc: subprocess.Popen, step: int) -> str:
    """Poll (bounded) until the server holds the run's eval/success_rate at ``step``; its run id."""
    import time

    exp = None
    for _ in range(3000):
        if proc.poll() is not None:
            pytest.fail("training ended before the server could be dropped")
        exp = exp or client.get_experiment_by_name("prompted-explore")
        runs = client.search_runs([exp.experiment_id]) if exp else []
        if runs and step in _steps(client, runs[0].info.run_id, "eval/success_rate"):
            return runs[0].info.run_id
        time.sleep(0.2)
    pytest.fail(f"eval/success_rate at step {step} never reached the server")


@pytest.mark.slow
def test_a_server_dropping_mid_run_fails_the_run_and_resume_writes_every_metric_once(tmp_path):
    """The server is SIGKILLed once it holds the first interval. The run fails at its next MLflow write,
    after that interval's write-ahead checkpoint, naming the server and resume=true. The server comes
    back on the same port and database; resume=true completes the same MLflow run with every eval step
    once: the missing interval from the checkpoint (RunRecorder.replay_checkpoint), the rest regenerated."""
    import mlflow

    from prompted_explore.agents.checkpoint import METRICS, read_checkpoint

    total, every, run_dir = 600, 150, tmp_path / "run"
    overrides = ["experiment=heuristic_sac_shaping", "guidance.t_guide=200", "budget=quick", f"budget.total_steps={total}",
                 f"budget.eval_every={every}", f"budget.checkpoint_every={every}", "budget.eval_episodes=2",
                 "budget.final_eval_episodes=2", "algo.learning_starts=50", "algo.batch_size=32", "logger.log_every=50",
                 "logger.gif=false"]
    with restartable_mlflow_server(tmp_path / "server") as server:
        args = train_args(run_dir, server.uri, overrides)
        client = mlflow.MlflowClient(tracking_uri=server.uri)
        with (tmp_path / "first.err").open("w") as err:
            proc = subprocess.Popen(args, cwd=tmp_path, env=run_env(), stdout=subprocess.DEVNULL, stderr=err)
            try:
                run_id = _wait_for_logged_eval(client, proc, every)
                server.crash()
                proc.wait(timeout=900)
            finally:
                if proc.poll() is None:
                    proc.kill()
                    proc.wait()
        stderr = (tmp_path / "first.err").read_text()
        assert proc.returncode != 0
        assert "TrackingServerLost" in stderr and f"{server.uri} stopped answering" in stderr and "resume=true" in stderr
        lost = read_checkpoint(run_dir / "checkpoint")
        pending = {s for k, _, s in json.loads((run_dir / "checkpoint" / METRICS).read_text()) if k == "eval/success_rate"}
        assert lost.num_timesteps in pending and lost.num_timesteps < total

        server.start()  # back on the same port, over the same database
        assert max(_steps(client, run_id, "eval/success_rate")) < lost.num_timesteps  # the interval is only on disk
        done = subprocess.run([*args, "resume=true"], cwd=tmp_path, env=run_env(), capture_output=True, text=True,
                              timeout=900)
        assert done.returncode == 0, done.stderr[-3000:]
        (run,) = client.search_runs([client.get_experiment_by_name("prompted-explore").experiment_id])
        assert run.info.run_id == run_id and run.info.status == "FINISHED"
        assert _steps(client, run_id, "eval/success_rate") == list(range(every, total + 1, every))  # none lost
        for key in run.data.metrics:  # none twice
            steps = _steps(client, run_id, key)
            assert len(steps) == len(set(steps)), (key, steps)
        assert _steps(client, run_id, "train/epsilon") == list(range(50, total + 1, 50))
