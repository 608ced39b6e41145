"""The PPO gate's SAC phase shared with llm_sac_shaping of the same seed: the key that decides when
two runs share it, and a forked gate run equal to an unforked one, metric for metric."""


import pytest
from omegaconf import open_dict

from prompted_explore.agents.low_level_snapshot import _this_llama_build, sac_phase_key
from prompted_explore.agents.run_state import RunState
from prompted_explore.core.run_identity import VOLATILE
from prompted_explore.run.config_compose import compose_train, with_paths

TINY = ["budget=quick", "budget.total_steps=240", "budget.eval_every=60", "budget.eval_episodes=2",
        "budget.final_eval_episodes=3", "budget.checkpoint_every=120", "algo.learning_starts=40", "algo.batch_size=32",
        "guidance.t_guide=40", "logger.log_every=20", "logger.progress_bar=false", "logger.gif=false"]


def _cfg(overrides, tmp_path=None, run="run", snapshots=True):
    cfg = compose_train(overrides)
    if tmp_path is not None:
        with_paths(cfg, tmp_path / run, tmp_path / "proposal_cache.sqlite", f"sqlite:///{tmp_path}/mlflow.db",
                   tmp_path / "snapshots" if snapshots else None)
    return cfg


def _key(overrides, step=21000, llama_build="0.3.38 | AVX2 = 1"):
    with open_dict(cfg := _cfg(overrides)):
        cfg.paths.root = "/x"
    return sac_phase_key(cfg, step, "c0ffee", VOLATILE, llama_build)


def test_the_gate_shares_its_sac_phase_with_llm_sac_shaping_of_the_same_seed_only():
    gate = _key(["experiment=llm_sac_ppo_gate", "seed=3"])
    assert gate == _key(["experiment=llm_sac_shaping", "seed=3"])
    assert gate != _key(["experiment=llm_sac_shaping", "seed=4"])
    assert gate != _key(["experiment=sac_shaping", "seed=3"])  # no LLM: another trajectory
    assert gate != _key(["experiment=llm_sac_shaping", "seed=3", "algo.learning_rate=1e-4"])
    assert gate != _key(["experiment=llm_sac_ppo_gate", "seed=3"], step=15000)  # another phase length
    assert gate == _key(["experiment=llm_sac_ppo_gate", "seed=3", "gate.k_grasp=0.5"])  # the gate's own terms
    # another llama.cpp build at the same commit (AVX-512 kernels round differently): another SAC phase
    assert gate != _key(["experiment=llm_sac_shaping", "seed=3"], llama_build="0.3.38 | AVX512 = 1")


def test_the_key_names_this_installs_llama_build_by_default():
    from prompted_explore.core.run_environment import llama_cpu_features

    with open_dict(cfg := _cfg(["experiment=llm_sac_ppo_gate", "seed=3"])):
        cfg.paths.root = "/x"
    default = sac_phase_key(cfg, 21000, "c0ffee", VOLATILE)
    assert default == sac_phase_key(cfg, 21000, "c0ffee", VOLATILE, _this_llama_build())
    assert llama_cpu_features() in _this_llama_build()
    assert default != sac_phase_key(cfg, 21000, "c0ffee", VOLATILE, _this_llama_build() + " (another)")


def _histories(client, run_id):
    keys = client.get_run(run_id).data.metrics.keys()
    timing = ("perf/", "time/fps", "time/time_elapsed")  # wall-clock figures differ between any two runs
    return {k: sorted((m.step, m.value) for m in client.get_metric_history(run_id, k))
            for k in keys if not k.startswith(timing)}


def test_forked_gate_run_equals_an_unforked_one(tmp_path):
    import mlflow

    from prompted_explore.train import train

    donor = train(_cfg(["experiment=llm_sac_shaping", *TINY], tmp_path, "donor"))
    snaps = list((tmp_path / "snapshots").iterdir())
    assert len(snaps) == 1 and (snaps[0] / "low_level.zip").exists()
    plain = train(_cfg(["experiment=llm_sac_ppo_gate", *TINY], tmp_path, "plain", snapshots=False))
    forked = train(_cfg(["experiment=llm_sac_ppo_gate", *TINY], tmp_path, "forked"))
    client = mlflow.tracking.MlflowClient(tracking_uri=f"sqlite:///{tmp_path}/mlflow.db")
    assert client.get_run(forked["run_id"]).data.tags.get("low_level_forked_from") == donor["run_id"]
    assert "low_level_forked_from" not in client.get_run(plain["run_id"]).data.tags
    a, b = _histories(client, plain["run_id"]), _histories(client, forked["run_id"])
    assert sorted(a) == sorted(b)
    for key in a:
        assert a[key] == b[key], key
    assert any(s <= 168 for s, _ in a["eval/success_rate"]) and any(s > 168 for s, _ in a["eval/success_rate"])
    assert a["time/iterations"] and all(s > 168 for s, _ in a["time/iterations"])  # PPO logs at method steps
    assert forked["success_rate"] == plain["success_rate"] and forked["action_sources"] == plain["action_sources"]
    # the forked run trained no SAC phase of its own: its proposal records are the donor's
    assert (tmp_path / "forked" / "proposals.jsonl").read_text() == (tmp_path / "donor" / "proposals.jsonl").read_text()


def test_no_finished_donor_means_no_fork(tmp_path):
    from prompted_explore.agents.low_level_snapshot import find_snapshot

    class Client:
        def get_run(self, run_id):
            raise KeyError(run_id)

    assert find_snapshot(tmp_path / "absent", Client()) is None
    (tmp_path / "s").mkdir()
    (tmp_path / "s" / "low_level.zip").write_bytes(b"")
    (tmp_path / "s" / "snapshot.json").write_text(RunState.boundary("gone", 1, {}, [], {}, None).to_json())
    assert find_snapshot(tmp_path / "s", Client()) is None  # its donor is not in this store


class _Finished:
    def get_run(self, run_id):
        return type("Run", (), {"info": type("Info", (), {"status": "FINISHED"})()})()


@pytest.mark.parametrize("text", ["{not json", "[]", '{"donor_run_id": "x"}', '{"run_id": "x", "phase": "?"}', ""])
def test_a_malformed_snapshot_is_ignored_not_fatal(tmp_path, text):
    from prompted_explore.agents.low_level_snapshot import find_snapshot

    (tmp_path / "low_level.zip").write_bytes(b"")
    (tmp_path / "snapshot.json").write_text(text)
    assert find_snapshot(tmp_path, _Finished()) is None


def test_a_snapshot_without_its_model_is_ignored(tmp_path):
    from prompted_explore.agents.low_level_snapshot import find_snapshot

    whole = RunState.boundary("x", 1, {}, [], {}, None)
    (tmp_path / "snapshot.json").write_text(whole.to_json())
    assert find_snapshot(tmp_path, _Finished()) is None
    (tmp_path / "low_level.zip").write_bytes(b"")
    assert find_snapshot(tmp_path, _Finished()) == whole
