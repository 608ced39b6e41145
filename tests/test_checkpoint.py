"""Checkpoints as the commit point of metrics: a kill anywhere around a checkpoint loses no metric
and logs none twice (the end-to-end SIGKILL tests are in test_train.py; these hit the exact windows)."""

from __future__ import annotations

import json

import pytest


@pytest.fixture()
def recorder(tmp_path):
    """A run recorder over a real SQLite store, checkpointing (so metrics wait for a commit point)."""
    from mlflow import MlflowClient

    from prompted_explore.run.recorder import RunRecorder
    from prompted_explore.tracking.metric_buffer import MetricBuffer

    client = MlflowClient(tracking_uri=f"sqlite:///{tmp_path}/mlflow.db")
    run_id = client.create_run(client.create_experiment("checkpoint-test")).info.run_id
    return RunRecorder(tmp_path, client, run_id, MetricBuffer(client, run_id, autocommit=False))


def _steps(rec, key):
    return sorted(m.step for m in rec.client.get_metric_history(rec.run_id, key))


def _checkpoint_with_interval(rec, steps):
    """A checkpoint written with the interval's metrics in it, killed before they went to MLflow."""
    from prompted_explore.agents.checkpoint import write_checkpoint
    from prompted_explore.agents.run_state import RunState

    for s in steps:
        rec.log({"eval/success_rate": s / 1000, "train/epsilon": 1 - s / 1000}, s)
    metrics = rec.take()
    write_checkpoint(rec.ckpt_dir, RunState(rec.run_id, num_timesteps=steps[-1], phase_timesteps=steps[-1]), None, metrics)
    return metrics


def test_the_recorders_checkpoint_writes_the_metrics_only_after_the_checkpoint_is_on_disk(recorder, monkeypatch):
    from prompted_explore.agents.run_state import RunState
    from prompted_explore.run import recorder as recorder_module

    recorder.log({"eval/success_rate": 0.5}, 100)
    assert _steps(recorder, "eval/success_rate") == []  # buffered until the commit point
    seen = []
    write = recorder_module.write_checkpoint

    def write_and_look(directory, state, model, metrics):
        write(directory, state, model, metrics)
        seen.append((list(metrics), _steps(recorder, "eval/success_rate")))

    monkeypatch.setattr(recorder_module, "write_checkpoint", write_and_look)
    recorder.checkpoint(RunState(recorder.run_id, num_timesteps=100, phase_timesteps=100), None)
    assert seen == [([("eval/success_rate", 0.5, 100)], [])]  # in the checkpoint, not yet in MLflow
    assert _steps(recorder, "eval/success_rate") == [100]  # then in MLflow
    assert recorder.replay_checkpoint() == 0


def test_a_kill_after_the_checkpoint_but_before_its_mlflow_write_is_repaired_on_resume(recorder):
    first = _checkpoint_with_interval(recorder, [100, 200])
    recorder.write(first)  # the first interval made it to MLflow
    _checkpoint_with_interval(recorder, [300, 400])  # killed here: the second did not
    assert _steps(recorder, "eval/success_rate") == [100, 200]
    assert recorder.replay_checkpoint() == 4
    assert _steps(recorder, "eval/success_rate") == [100, 200, 300, 400]
    assert _steps(recorder, "train/epsilon") == [100, 200, 300, 400]
    assert recorder.replay_checkpoint() == 0  # a second resume writes nothing twice
    assert _steps(recorder, "eval/success_rate") == [100, 200, 300, 400]


def test_a_kill_in_the_middle_of_the_mlflow_write_completes_only_the_missing_part(recorder):
    metrics = _checkpoint_with_interval(recorder, [100, 200, 300])
    recorder.write(metrics[:3])  # one batch of several landed before the kill
    assert recorder.replay_checkpoint() == 3
    for key in ("eval/success_rate", "train/epsilon"):
        assert _steps(recorder, key) == [100, 200, 300]


def test_a_kill_between_the_checkpoint_renames_resumes_from_the_previous_one(tmp_path, recorder):
    from prompted_explore.agents.checkpoint import read_checkpoint

    _checkpoint_with_interval(recorder, [100])
    ckpt = tmp_path / "checkpoint"
    ckpt.rename(tmp_path / "checkpoint.old")  # write_checkpoint's first rename done, the second not
    state = read_checkpoint(ckpt)
    assert state is not None and state.num_timesteps == 100
    assert json.loads((ckpt / "metrics.json").read_text())[0][2] == 100
    assert not (tmp_path / "checkpoint.old").exists()


def test_no_checkpoint_reads_as_none(tmp_path):
    from prompted_explore.agents.checkpoint import read_checkpoint

    assert read_checkpoint(tmp_path / "checkpoint") is None


def test_the_run_state_reads_back_as_written_and_refuses_what_is_not_one(tmp_path):
    from prompted_explore.agents.checkpoint import read_checkpoint, write_checkpoint
    from prompted_explore.agents.run_state import GATE, RunState

    state = RunState("r1", GATE, 350, 100, {"reached": {"0.5": 200}, "history": [{"step": 100}], "recent": [1.0]},
                     {"rng": {"state": 2**100}, "counts": {"llm": 3}}, low_steps=250, sac_sources={"llm": 3},
                     sac_history=[{"step": 100}], gate_env={"lambda": 0.1, "t": 350, "sources": {}})
    write_checkpoint(tmp_path / "checkpoint", state)
    assert read_checkpoint(tmp_path / "checkpoint") == state
    boundary = RunState.boundary("r2", 250, {0.5: 200}, [{"step": 100}], {"llm": 3}, None)
    assert (boundary.phase, boundary.phase_timesteps, boundary.low_steps) == (GATE, 0, 250)
    assert boundary.callback == {"reached": {"0.5": 200}, "history": [], "recent": []}  # the gate's own callback
    for text in ("{not json", "[]", '{"phase": "sac"}', '{"run_id": "x", "phase": "ppo"}'):
        (tmp_path / "checkpoint" / "state.json").write_text(text)
        with pytest.raises(ValueError, match="not a checkpoint of this project"):
            read_checkpoint(tmp_path / "checkpoint")


def test_resume_cuts_the_proposal_records_written_after_the_checkpoint_and_keeps_them(tmp_path):
    """The resumed run proposes the steps after the checkpoint again and its log appends: without the
    cut those records would be counted twice (valid rate, per-reason counts)."""
    from prompted_explore.agents.checkpoint import rewind_proposals, write_checkpoint
    from prompted_explore.agents.run_state import RunState

    log = tmp_path / "proposals.jsonl"
    before = "".join(json.dumps({"reason": "ok", "i": i}) + "\n" for i in range(3))
    after = "".join(json.dumps({"reason": "ok", "i": i}) + "\n" for i in range(3, 5))
    log.write_text(before)
    write_checkpoint(tmp_path / "checkpoint", RunState(run_id="r", num_timesteps=3))
    assert rewind_proposals(tmp_path / "checkpoint") is None  # nothing written since
    log.write_text(before + after)  # the run went on, then was killed
    tail = rewind_proposals(tmp_path / "checkpoint")
    assert log.read_text() == before and tail.read_text() == after
    assert tail.name == "proposals.jsonl.after-checkpoint-1"
    log.write_text(before + after)
    assert rewind_proposals(tmp_path / "checkpoint").name == "proposals.jsonl.after-checkpoint-2"  # never overwrites


def test_where_to_look_names_the_folder_and_the_run_and_survives_a_store_that_is_gone(recorder, monkeypatch):
    text = recorder.where_to_look("sqlite:///x.db")
    assert f"run folder:  {recorder.out}" in text and f"/runs/{recorder.run_id}" in text and "mlflow ui" in text

    def gone(*a, **k):
        raise ConnectionError("server gone")

    monkeypatch.setattr(recorder.client, "get_run", gone)
    assert f"run {recorder.run_id}" in recorder.where_to_look("http://127.0.0.1:9")
