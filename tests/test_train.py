"""The Hydra training app: every group and experiment composes; smoke runs write the named metrics
to a temporary MLflow store; the same seed gives the same evaluation."""

import json
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from first_setting import FIRST_SETTING
from prompted_explore.core.project import CONF
from prompted_explore.run.config_compose import compose_train, with_paths

EXPERIMENTS = sorted(p.stem for p in (CONF / "experiment").glob("*.yaml"))


def _compose(overrides, tmp_path=None):
    cfg = compose_train(overrides, hydra_config=tmp_path is not None)
    if tmp_path is not None:
        with_paths(cfg, tmp_path / "run", tmp_path / "proposal_cache.sqlite", f"sqlite:///{tmp_path}/mlflow.db",
                   tmp_path / "snapshots")
    return cfg


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_every_experiment_composes(experiment):
    cfg = _compose([f"experiment={experiment}"])
    assert cfg.method == experiment
    assert cfg.algo.net_arch == [256, 256]  # shared by every method


@pytest.mark.parametrize(
    "override",
    ["shaping=none", "guidance=off", "proposer=heuristic", "proposer=random", "proposer=gpt4o_mini",
     "proposer=openai_compatible", "proposer=embedded_json_schema", "budget=paper", "gate=ppo", "algo=ppo_gate",
     "sweep=t_guide_seeds", "sweep=method_seeds", "sweep=calibration", "env=push_grasp_world", "env=push_grasp_close", "shaping=push_first_v0"],
)
def test_every_group_option_composes(override):
    assert _compose([override]) is not None


def test_typo_fails_at_compose_time():
    from hydra.errors import ConfigCompositionException

    with pytest.raises(ConfigCompositionException):
        _compose(["budget.total_step=10"])


def _smoke(tmp_path, extra):
    from prompted_explore.train import train

    cfg = _compose(["budget=quick", "budget.total_steps=240", "budget.eval_every=120", "budget.eval_episodes=3",
                    "budget.final_eval_episodes=3", "algo.learning_starts=60", "algo.batch_size=32",
                    "logger.log_every=60", "logger.progress_bar=false", "logger.gif=false", *extra], tmp_path)
    return cfg, train(cfg)



def _gate(**over):
    """Test numbers for the gate's MDP (not the project's values: those live in conf/gate/, builders.gate_config)."""
    from prompted_explore.agents.ppo_gate import GateConfig

    base = dict(k_prog=0.5, k_grasp=0.02, target_grasp_rate=0.5, dual_lr=0.05, lambda_init=0.0,
                clearance=0.04, mode_prior=None)
    return GateConfig(**{**base, **over})

def _metrics(tmp_path, run_id):
    import mlflow

    client = mlflow.tracking.MlflowClient(tracking_uri=f"sqlite:///{tmp_path}/mlflow.db")
    return client.get_run(run_id).data, client


@pytest.mark.parametrize("experiment", ["heuristic_sac_shaping", "sac_sparse", "llm_sac_shaping", "random_sac_shaping"])
def test_smoke_run_writes_the_named_metrics(tmp_path, experiment):
    extra = {"sac_sparse": [], "llm_sac_shaping": ["guidance.t_guide=40"]}.get(experiment, ["guidance.t_guide=150"])
    cfg, res = _smoke(tmp_path, [f"experiment={experiment}", *extra])
    data, client = _metrics(tmp_path, res["run_id"])
    for name in ("eval/success_rate", "eval/success_rate/low", "train/epsilon", "train/llm_actions", "perf/steps_per_s",
                 "final/success_rate"):
        assert name in data.metrics, name
    assert any(k.startswith("losses/") for k in data.metrics)
    assert data.params["method"] == experiment
    assert client.get_run(res["run_id"]).info.status == "FINISHED"
    assert {"mlflow.user", "mlflow.source.name", "config_hash", "git_commit"} <= set(data.tags)  # as start_run gave them
    arts = {a.path for a in client.list_artifacts(res["run_id"])}
    assert {"config.yaml", "final_eval.csv", "model.zip"} <= arts
    if experiment != "sac_sparse":
        assert res["action_sources"]["llm"] > 0  # proposals were executed inside the window
        assert "proposals.jsonl" in arts and "train/llm_fallbacks" in data.metrics
        assert 0.0 <= data.metrics["train/proposals_valid_rate"] <= 1.0
        # the per-reason counts of the run agree with its proposal records, line by line
        from collections import Counter

        from prompted_explore.guidance.proposers import reason_kind

        records = [json.loads(line) for line in (tmp_path / "run" / "proposals.jsonl").read_text().splitlines()]
        reasons = json.loads((tmp_path / "run" / "proposal_reasons.json").read_text())
        assert reasons == dict(Counter(reason_kind(r["reason"]) for r in records)) and "proposal_reasons.json" in arts
        assert data.metrics["final/proposals_valid_rate"] == pytest.approx(reasons.get("ok", 0) / len(records))
        assert all(data.metrics[f"final/proposals/{k}"] == v for k, v in reasons.items())
        # the guide's wall time: at least what the proposal records say the answers took (the embedded LLM's
        # latency is measured inside the call that the mixer times); never under final/ (not a result)
        assert data.metrics["perf/proposal_s"] >= sum(r["latency_s"] for r in records) - 1e-6
        assert "perf/proposal_s_per_call" in data.metrics
        # and make train's closing lines say it: calls and seconds in the run's summary
        assert res["proposals"] == len(records) and res["proposal_s"] == round(data.metrics["perf/proposal_s"], 1)
    else:
        assert res["action_sources"].get("llm", 0) == 0 and "proposals" not in res


def test_same_seed_same_eval(tmp_path):
    _, a = _smoke(tmp_path / "a", ["experiment=sac_shaping", "seed=3"])
    _, b = _smoke(tmp_path / "b", ["experiment=sac_shaping", "seed=3"])
    da, _ = _metrics(tmp_path / "a", a["run_id"])
    db, _ = _metrics(tmp_path / "b", b["run_id"])
    assert da.metrics["eval/success_rate"] == db.metrics["eval/success_rate"]
    assert a["success_rate"] == b["success_rate"]
    assert OmegaConf is not None


def test_gate_smoke_run_and_dual_update(tmp_path):
    cfg, res = _smoke(tmp_path, ["experiment=llm_sac_ppo_gate", "proposer=heuristic", "guidance.t_guide=150",
                                 "algo.ppo.n_steps=64", "algo.ppo.batch_size=32", "gate.low_level_fraction=0.5"])
    data, client = _metrics(tmp_path, res["run_id"])
    assert "eval/success_rate" in data.metrics and "final/success_rate" in data.metrics
    arts = {a.path for a in client.list_artifacts(res["run_id"])}
    assert {"model.zip", "low_level.zip"} <= arts
    # the gate can start from a saved low level (here: the one just trained)
    cfg2, res2 = _smoke(tmp_path / "b", ["experiment=llm_sac_ppo_gate", "guidance=off", "algo.ppo.n_steps=64",
                                         "algo.ppo.batch_size=32", f"gate.low_level={tmp_path}/run/low_level.zip"])
    assert cfg2.method == "sac_ppo_gate"  # no window: the label says so (run_identity)
    assert 0.0 <= res2["success_rate"] <= 1.0 and res2["action_sources"].get("llm", 0) == 0
    assert res2["action_sources"]["policy"] > 0  # the whole budget went to the gate over the given low level


def test_dual_ascent_on_the_grasp_rate():
    from prompted_explore.agents.ppo_gate import DualGraspRate

    d = DualGraspRate(target=0.5, lr=0.1)
    assert d.update(1.0) == pytest.approx(0.05)  # grasping too often raises lambda
    assert d.update(1.0) == pytest.approx(0.10)
    assert d.update(0.0) == pytest.approx(0.05)  # too rarely lowers it
    assert d.update(0.0) == pytest.approx(0.0)
    assert d.update(0.0) == 0.0  # projected: never negative


def test_gate_reward_is_potential_based():
    from prompted_explore.agents.ppo_gate import GateEnv
    from prompted_explore.envs.env import PushGraspEnv

    class FixedLowLevel:  # a test double for the SAC low level: a fixed, harmless push in the air
        def predict(self, obs, deterministic=True):
            import numpy as np

            a = np.zeros(9, dtype=np.float32)
            a[5:9] = [-1.0, -1.0, 1.0, -1.0]
            return a, None

    env = GateEnv(PushGraspEnv(config=FIRST_SETTING, max_primitives=3), FixedLowLevel(), _gate(k_prog=1.0, k_grasp=0.1),
                  gamma=0.9)
    env.reset(seed=0, options={"occlusion": "low"})
    _, r, *_ = env.step(0)  # push: the target stays free, Phi = 1 -> 1 * (0.9 * 1 - 1) = -0.1
    assert r == pytest.approx(-0.1, abs=1e-6)


def test_the_evaluation_schedule_is_denser_early():
    """budget.eval_early_every/until: evaluations every 250 steps to 5,000, then every 1,000 (paper)."""
    from prompted_explore.agents.callbacks import Monitoring

    m = Monitoring(1000, 30, (0.7,), 0, 1_000_003, 30000, 100, False, eval_early_every=250, eval_early_until=5000)
    steps = [n for n in range(0, 30001) if m.evaluates_at(n)]
    assert steps[:5] == [250, 500, 750, 1000, 1250] and 4750 in steps and 5250 not in steps
    assert len(steps) == 20 + 25 and steps[-1] == 30000
    assert [n for n in range(0, 3001) if Monitoring(1000, 30, (), 0, 1_000_003, 3000, 100, False, 0, 0).evaluates_at(n)] == [1000, 2000, 3000]
    paper = _compose(["budget=paper"]).budget
    assert (paper.eval_early_every, paper.eval_early_until) == (250, 5000)


class _ModeLowLevel:
    """A test double for the SAC low level whose mode is decided by the observation's first entry
    (grasp when it is positive), so the gate's prior can be checked against a known answer."""

    def predict(self, obs, deterministic=True):
        import numpy as np

        a = np.zeros(9, dtype=np.float32)
        a[0] = 1.0 if float(np.asarray(obs).reshape(-1)[0]) > 0 else -1.0
        return a, None


@pytest.mark.parametrize("prior", [0.9, 0.7])
def test_an_untrained_gate_with_the_mode_prior_follows_the_low_levels_mode(prior):
    """gate.mode_prior = p: before any PPO update the gate picks the low level's own mode with
    probability p (argmax: always), in both directions; the uniform gate does not."""
    import numpy as np
    import torch as th
    from stable_baselines3 import PPO

    from prompted_explore.agents.ppo_gate import GateEnv, GatePolicy, ModePriorPolicy, with_mode
    from prompted_explore.envs.env import PushGraspEnv

    env = GateEnv(PushGraspEnv(config=FIRST_SETTING, max_primitives=3), _ModeLowLevel(), _gate(mode_prior=prior), gamma=0.95)
    obs, _ = env.reset(seed=0, options={"occlusion": "low"})
    assert env.observation_space.shape[0] == obs.shape[0] == env.env.observation_space.shape[0] + 1
    gate = PPO(ModePriorPolicy, env, seed=0, device="cpu", n_steps=8, batch_size=8,
               policy_kwargs={"net_arch": [64, 64], "mode_prior": prior})
    policy = GatePolicy(gate, _ModeLowLevel(), prior)
    rng = np.random.default_rng(0)
    for _ in range(20):
        raw = rng.uniform(-1, 1, size=env.env.observation_space.shape).astype(np.float32)
        want = 1 if raw[0] > 0 else 0
        assert (policy(raw, {})[0] >= 0) == (want == 1)  # deterministic: the low level's mode
        dist = gate.policy.get_distribution(th.as_tensor(with_mode(raw, 1.0 if want else -1.0))[None])
        p_follow = float(dist.distribution.probs[0, want].detach())
        assert p_follow == pytest.approx(prior, abs=0.02)  # f(s) starts near 0 (SB3's output gain 0.01)
    # the uniform gate (mode_prior None) sees no mode feature and starts at p ~ 0.5
    env_u = GateEnv(PushGraspEnv(config=FIRST_SETTING, max_primitives=3), _ModeLowLevel(), _gate(), gamma=0.95)
    env_u.reset(seed=0, options={"occlusion": "low"})
    gate_u = PPO("MlpPolicy", env_u, seed=0, device="cpu", n_steps=8, batch_size=8)
    probs = gate_u.policy.get_distribution(th.as_tensor(obs[:-1])[None]).distribution.probs.detach()
    assert float(probs.max()) < 0.55
    env.close(), env_u.close()


def test_a_relative_grasp_rate_target_is_the_low_levels_own_rate():
    """target_grasp_rate null: lambda grows only when the gate grasps more often than the low level
    would have in the same states; following the low level leaves it at 0."""
    from prompted_explore.agents.ppo_gate import DualGraspRate, GateEnv
    from prompted_explore.envs.env import PushGraspEnv

    d = DualGraspRate(target=None, lr=0.1)
    assert d.update(1.0, own_rate=1.0) == 0.0  # as often as the low level: no penalty
    assert d.update(1.0, own_rate=0.5) == pytest.approx(0.05)
    with pytest.raises(ValueError, match="own rate"):
        d.update(1.0)

    class PushingLowLevel(_ModeLowLevel):  # always pushes (in the air: the scene stays as it is)
        def predict(self, obs, deterministic=True):
            import numpy as np

            a = np.zeros(9, dtype=np.float32)
            a[0], a[5:9] = -1.0, [-1.0, -1.0, 1.0, -1.0]
            return a, None

    cfg = _gate(target_grasp_rate=None, dual_lr=0.1, mode_prior=0.9)
    follow = GateEnv(PushGraspEnv(config=FIRST_SETTING, max_primitives=3), PushingLowLevel(), cfg, gamma=0.95)
    follow.reset(seed=0, options={"occlusion": "low"})
    done = False
    while not done:  # the gate follows: three pushes, as the low level would
        _, _, term, trunc, _ = follow.step(0)
        done = term or trunc
    assert follow.dual.value == 0.0
    overrule = GateEnv(PushGraspEnv(config=FIRST_SETTING, max_primitives=3), PushingLowLevel(), cfg, gamma=0.95)
    overrule.reset(seed=0, options={"occlusion": "high"})
    done, n = False, 0
    while not done:  # the gate grasps where the low level would push
        _, _, term, trunc, _ = overrule.step(1)
        done, n = term or trunc, n + 1
    assert overrule.dual.value == pytest.approx(0.1)  # rate 1 against the low level's 0
    follow.close(), overrule.close()


def test_gate_mode_prior_out_of_range_is_refused():

    with pytest.raises(ValueError, match="mode_prior"):
        _gate(mode_prior=1.0)
    with pytest.raises(ValueError, match="mode_prior"):
        _gate(mode_prior=0.2)


def _kill_and_resume(tmp_path, overrides, killed_when, total, resume="true"):
    """Start a real training process, SIGKILL it once ``killed_when(state.json)`` holds, resume it;
    returns (state at the kill, MLflow client, the run)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import mlflow

    run_dir, uri = tmp_path / "run", f"sqlite:///{tmp_path}/mlflow.db"
    args = [sys.executable, "-m", "prompted_explore.train", *overrides, "budget=quick",
            f"budget.total_steps={total}", "budget.eval_episodes=2", "budget.final_eval_episodes=2",
            "algo.learning_starts=50", "algo.batch_size=32", "logger.log_every=50", "logger.progress_bar=false",
            "logger.gif=false", f"logger.tracking_uri={uri}", f"hydra.run.dir={run_dir}"]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(args, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    state = run_dir / "checkpoint" / "state.json"
    for _ in range(1500):  # poll (bounded) until the wanted checkpoint is on disk
        try:  # the checkpoint directory is swapped by two renames: it may vanish between exists and read
            if killed_when(json.loads(state.read_text())):
                break
        except (FileNotFoundError, json.JSONDecodeError):
            pass
        if proc.poll() is not None:
            pytest.fail("training ended before it could be killed")
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    from prompted_explore.agents.checkpoint import read_checkpoint

    killed = read_checkpoint(state.parent)  # (repairs a kill between its renames, as resume does)
    done = subprocess.run([*args, f"resume={resume}"], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    runs = client.search_runs([client.get_experiment_by_name("prompted-explore").experiment_id])
    assert len(runs) == 1  # the same MLflow run was continued
    run = runs[0]
    assert run.info.status == "FINISHED" and "final/success_rate" in run.data.metrics
    # the end of the output tells a newcomer where to look: the folder and the MLflow run's page
    assert f"run folder:  {tmp_path / 'run'}" in done.stderr and f"/runs/{run.info.run_id}" in done.stderr
    for key in ("eval/success_rate", "train/epsilon", "perf/steps_per_s"):
        steps = [m.step for m in client.get_metric_history(run.info.run_id, key)]
        assert len(steps) == len(set(steps)), (key, steps)  # nothing logged twice
        assert max(steps) >= total - 150
    assert json.loads(state.read_text())["num_timesteps"] == total
    return killed, client, run


def test_resume_after_kill_continues_the_run_without_duplicate_metrics(tmp_path):
    killed, client, run = _kill_and_resume(
        tmp_path, ["experiment=heuristic_sac_shaping", "budget.checkpoint_every=150", "budget.eval_every=150",
                   "guidance.t_guide=200"],
        lambda s: s["num_timesteps"] >= 300, total=600, resume="auto")  # what make reproduce-table passes
    assert 300 <= killed.num_timesteps < 600
    assert any(k.startswith("losses/") for k in run.data.metrics)  # SB3's logger reaches MLflow after resume too
    records = [json.loads(line) for line in (tmp_path / "run" / "proposals.jsonl").read_text().splitlines()]
    assert sum(r["valid"] for r in records) == run.data.metrics["final/llm_actions"]  # none counted twice


def test_resume_after_kill_in_the_gate_phase(tmp_path):
    killed, client, run = _kill_and_resume(
        tmp_path, ["experiment=llm_sac_ppo_gate", "proposer=heuristic", "guidance.t_guide=150",
                   "budget.checkpoint_every=100", "budget.eval_every=100", "gate.low_level_fraction=0.5",
                   "algo.ppo.n_steps=64", "algo.ppo.batch_size=32"],
        lambda s: s.get("phase") == "gate" and s["phase_timesteps"] >= 100, total=500)
    assert killed.phase == "gate" and killed.low_steps == 250
    assert 350 <= killed.num_timesteps < 500
    evals = [m.step for m in client.get_metric_history(run.info.run_id, "eval/success_rate")]
    assert sorted(evals) == [100, 200, 300, 400, 500]  # SAC phase, then the gate; none lost, none twice
    assert run.data.metrics["final/llm_actions"] > 0  # the SAC phase's guidance counts survived the kill


def test_a_mistyped_proposer_key_fails_at_start_naming_it():
    from prompted_explore.train import check_consistency

    check_consistency(_compose(["experiment=llm_sac_shaping"]))
    with pytest.raises(ValueError, match="max_tokens"):
        check_consistency(_compose(["experiment=llm_sac_shaping", "proposer.max_tokens=many"]))
    with pytest.raises(ValueError, match="n_thread"):
        check_consistency(_compose(["experiment=llm_sac_shaping", "+proposer.embedded.n_thread=2"]))


def test_gate_needs_its_algo():
    from prompted_explore.train import check_consistency

    with pytest.raises(ValueError, match="algo=ppo_gate"):
        check_consistency(_compose(["gate=ppo"]))
    with pytest.raises(ValueError, match="gate=ppo"):
        check_consistency(_compose(["algo=ppo_gate"]))
    check_consistency(_compose(["experiment=llm_sac_ppo_gate"]))


def _sweep(tmp_path, overrides, uri_override=None, launcher=("hydra/launcher=joblib", "hydra.launcher.n_jobs=2"),
           expect_failure=False):
    """A real Hydra multirun (joblib, 2 jobs, unless ``launcher`` says otherwise) into a temporary store; returns its
    runs (and, ``expect_failure``, the finished command too)."""
    from sweeps import run_sweep, store_runs, tiny_budget

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    done = run_sweep(tmp_path, [*overrides, *launcher, *tiny_budget(), uri_override or f"logger.tracking_uri={uri}"],
                     timeout=600, expect_failure=expect_failure)
    return (store_runs(uri), done) if expect_failure else store_runs(uri)


def test_joblib_multirun_lands_children_under_one_parent(tmp_path):
    runs = _sweep(tmp_path, ["experiment=sac_sparse", "seed=0,1"])
    parents = [r for r in runs if r.data.tags.get("sweep") == "true"]
    children = [r for r in runs if r.data.tags.get("mlflow.parentRunId")]
    assert len(parents) == 1 and len(children) == 2
    assert {c.data.tags["mlflow.parentRunId"] for c in children} == {parents[0].info.run_id}
    assert {c.data.tags["seed"] for c in children} == {"0", "1"}
    assert all("final/success_rate" in c.data.metrics for c in children)


def test_sweep_parent_resolves_a_store_under_the_project_root(tmp_path):
    """The default store is sqlite:///${paths.root}/...: ${hydra:runtime.cwd} must resolve in the
    launching process too, or the sweep gets no parent run and its jobs race on creating the store."""
    runs = _sweep(tmp_path, ["experiment=sac_sparse", "seed=0,1"],
                  uri_override="logger.tracking_uri=sqlite:///${paths.root}/mlflow.db")  # cwd is tmp_path
    parents = [r for r in runs if r.data.tags.get("sweep") == "true"]
    children = [r for r in runs if r.data.tags.get("mlflow.parentRunId")]
    assert len(parents) == 1 and len(children) == 2
    assert all(c.info.status == "FINISHED" for c in children)


@pytest.mark.parametrize("launcher", [
    ("hydra/launcher=joblib", "hydra.launcher.n_jobs=2"), ("hydra/launcher=basic",),
    pytest.param(("hydra/launcher=slurm_local", "hydra.launcher.cpus_per_task=1", "hydra.launcher.mem_gb=2"),
                 marks=pytest.mark.slow)], ids=["joblib", "basic", "submitit"])
def test_a_failing_sweep_job_is_recorded_the_others_finish_and_the_sweep_exits_non_zero(tmp_path, launcher):
    # a broken scene file fails that job once its run is open (the training env loads it); the other must
    # still run. (A config value outside its domain fails before any run opens: test_config_domains.py.)
    # The sweep then exits non-zero naming the failed job and its error's first line; its parent run is FAILED.
    broken = tmp_path / "broken.yaml"
    broken.write_text("format: not-a-scene\n")
    runs, done = _sweep(tmp_path, ["experiment=sac_shaping", f"env.scene_files=[],[{broken}]"], launcher=launcher,
                        expect_failure=True)
    children = sorted((r for r in runs if r.data.tags.get("mlflow.parentRunId")), key=lambda r: r.info.status)
    assert [c.info.status for c in children] == ["FAILED", "FINISHED"]
    assert str(broken) in children[0].data.params["env.scene_files"]
    assert "final/success_rate" in children[1].data.metrics
    parent = next(r for r in runs if r.data.tags.get("sweep") == "true")
    assert parent.info.status == "FAILED"
    assert "1 job(s) of the sweep failed" in done.stderr and f"env.scene_files=[{broken}]" in done.stderr
    failed_tags = [v for k, v in parent.data.tags.items() if k.startswith("failed_job.")]
    assert len(failed_tags) == 1 and "broken.yaml" in failed_tags[0]


def test_hard_variant_options_restore_the_first_setting():
    """env=push_grasp_world shaping=push_first_v0 algo.ent_coef=auto algo.gamma=0.95 is the setting
    of experiments/results/archive/paper_world_v0/, env=push_grasp_close that of paper_close_0a6226a/; the
    defaults are the calibrated ones (docs/calibration.md)."""
    hard = _compose(["experiment=sac_shaping", "env=push_grasp_world", "shaping=push_first_v0"])
    assert (hard.env.action.frame, hard.env.observation.scaling) == ("world", "none")
    assert (hard.shaping.lambda_0, hard.shaping.n_push, hard.shaping.kappa_tax) == (0.2, 2, 0.1)
    assert hard.env.motion.blocked_grasp == "close"
    close = _compose(["experiment=sac_shaping", "env=push_grasp_close"])  # experiments/results/archive/paper_close_0a6226a/
    assert (close.env.action.frame, close.env.motion.blocked_grasp) == ("target", "close")
    default = _compose(["experiment=sac_shaping"])
    assert (default.env.action.frame, default.env.observation.scaling) == ("target", "none")
    assert default.env.motion.blocked_grasp == "abort"
    assert (default.algo.gamma, str(default.algo.ent_coef), default.shaping.lambda_0) == (0.9, "0.01", 0.02)


def test_the_final_evaluation_scene_folder_is_one_config_key(tmp_path):
    from prompted_explore.train import check_consistency

    cfg = _compose(["experiment=sac_shaping", "budget=paper"], tmp_path)
    assert cfg.paths.eval_scenes == str(Path(cfg.paths.root) / "experiments" / "scenes")
    check_consistency(cfg)  # the shipped folder is there
    with pytest.raises(ValueError, match="paths.eval_scenes"):
        check_consistency(_compose(["experiment=sac_shaping", "budget=paper", f"paths.eval_scenes={tmp_path}/none"],
                                   tmp_path))


@pytest.mark.parametrize("name", sorted(p.stem for p in (CONF / "proposer").glob("*.yaml")))
def test_a_proposer_config_reads_the_same_through_hydra_and_the_loader(name):
    """Variants inherit from embedded.yaml (defaults list) and state only what they change; the
    loader that eval_proposer and the tests use composes them as Hydra does."""
    from prompted_explore.guidance.factory import load_proposer_config

    assert load_proposer_config(name) == OmegaConf.to_container(_compose([f"proposer={name}"]).proposer, resolve=True)
    if name.startswith("embedded_"):
        assert "defaults" in (CONF / "proposer" / f"{name}.yaml").read_text()


def test_every_job_of_the_window_sweep_has_its_own_folder():
    """sweep=t_guide_seeds varies the window at a fixed seed: the jobs' folders (hydra.sweep.subdir is the
    run name) must differ, or jobs of one seed would write one checkpoint."""
    names = {_compose(["experiment=llm_sac_shaping", "sweep=t_guide_seeds", f"guidance.t_guide={t}", f"seed={s}"]).run_name
             for t in (0, 1000, 2500, 5000, 10000) for s in (0, 1)}
    assert len(names) == 10 and "sac_shaping__tguide0__seed0" in names and "llm_sac_shaping__tguide1000__seed1" in names


def test_a_fresh_run_sets_an_earlier_attempts_proposal_records_aside(tmp_path):
    """A run killed before its first checkpoint leaves proposals.jsonl behind; the fresh run in that
    folder writes only its own records (the log appends) and keeps the old ones beside it."""
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    stale = '{"reason": "ok", "from": "an earlier attempt"}\n'
    (run_dir / "proposals.jsonl").write_text(stale)
    cfg, res = _smoke(tmp_path, ["experiment=heuristic_sac_shaping", "guidance.t_guide=100", "resume=auto"])
    records = [json.loads(line) for line in (run_dir / "proposals.jsonl").read_text().splitlines()]
    assert records and not any(r.get("from") == "an earlier attempt" for r in records)
    assert sum(r["valid"] for r in records) == res["action_sources"]["llm"]  # this run's proposals, each once
    assert (run_dir / "proposals.jsonl.stale-1").read_text() == stale


@pytest.mark.parametrize("experiment", ["sac_shaping", "llm_sac_ppo_gate"])
def test_sb3_hyperparameters_pass_through_from_the_yaml_and_none_is_dropped(experiment):
    import inspect

    from stable_baselines3 import PPO, SAC

    from prompted_explore.run.builders import PROJECT_ALGO_KEYS, sb3_kwargs

    cfg = _compose([f"experiment={experiment}"])
    blocks = [(SAC, cfg.algo)] + ([(PPO, cfg.algo.ppo)] if cfg.algo.get("ppo") else [])
    for cls, block in blocks:
        params = inspect.signature(cls.__init__).parameters
        unknown = [k for k in block if k not in params and k not in PROJECT_ALGO_KEYS]
        assert unknown == [], f"{cls.__name__}: YAML keys that reach no constructor: {unknown}"
        kw = sb3_kwargs(cls, block, seed=1)
        assert all(kw[k] == block[k] for k in block if k in params and k not in ("target_entropy",) + PROJECT_ALGO_KEYS)
        assert kw["policy_kwargs"] == {"net_arch": list(block.net_arch)} and kw["seed"] == 1


def test_the_runtime_configs_come_from_the_yaml_alone():
    """No second set of defaults: the dataclasses have none, and the builders fill every field from conf/."""
    import dataclasses

    from prompted_explore.agents.callbacks import Monitoring
    from prompted_explore.agents.ppo_gate import GateConfig
    from prompted_explore.guidance.backends import LiteLLMBackend
    from prompted_explore.guidance.schedule import EpsilonSchedule
    from prompted_explore.run.builders import gate_config, shaping_config
    from prompted_explore.shaping import PushFirstConfig

    for cls in (GateConfig, PushFirstConfig):
        assert all(f.default is dataclasses.MISSING for f in dataclasses.fields(cls)), cls.__name__
    # the fields conf/ sets (budget, logger, guidance, proposer): none keeps a default beside the YAML's
    for cls, keys in ((Monitoring, ("log_every", "progress", "eval_early_every", "eval_early_until")),
                      (EpsilonSchedule, ("t_guide", "eps0", "schedule", "decay_to", "steps")),
                      (LiteLLMBackend, ("api_base", "api_key_env", "temperature", "max_tokens", "timeout_s", "num_retries",
                                        "response_format", "stop", "endpoint"))):
        defaults = {f.name for f in dataclasses.fields(cls) if f.default is not dataclasses.MISSING} & set(keys)
        assert not defaults, (cls.__name__, sorted(defaults))
    cfg = _compose(["experiment=llm_sac_ppo_gate"])
    g = gate_config(cfg)
    assert (g.mode_prior, g.target_grasp_rate) == (cfg.gate.mode_prior, cfg.gate.target_grasp_rate)
    s = shaping_config(cfg)
    assert (s.lambda_0, s.n_push, s.t_max) == (cfg.shaping.lambda_0, cfg.shaping.n_push, cfg.env.task.max_primitives)


def test_each_config_group_with_a_runtime_class_has_it_as_its_one_spec():
    """shaping and gate: the Hydra schema is the runtime dataclass's fields plus the group's selectors, so a
    key the class lacks fails at compose time and every key the class has is typed by it."""
    import dataclasses

    from omegaconf import OmegaConf
    from omegaconf.errors import ConfigAttributeError, ValidationError

    from prompted_explore.agents.ppo_gate import GateConfig
    from prompted_explore.run.config_schema import GateConf, ShapingConf, group_schema
    from prompted_explore.shaping import PushFirstConfig

    names = lambda cls: [f.name for f in dataclasses.fields(cls)]  # noqa: E731
    assert names(ShapingConf) == ["name", "enabled", *names(PushFirstConfig)]
    assert names(GateConf) == ["name", "enabled", "low_level", "low_level_fraction", *names(GateConfig)]
    with pytest.raises(Exception, match="shaping.lambda_zero"):
        _compose(["shaping.lambda_zero=1.0"])
    with pytest.raises(Exception, match="gate.k_prog"):
        _compose(["gate.k_prog=lots"])

    @dataclasses.dataclass(frozen=True)
    class Toy:
        rate: float
        prior: float | None

    node = OmegaConf.structured(group_schema("ToyConf", Toy, name=(str, "toy")))
    node.prior, node.rate = None, 2  # the runtime class's types: Optional kept, an int widened to float
    assert OmegaConf.to_container(node) == {"name": "toy", "rate": 2.0, "prior": None}
    with pytest.raises(ValidationError):
        node.rate = "fast"
    with pytest.raises(ConfigAttributeError, match="rates"):
        node.rates = 1.0


def test_the_gate_discounts_its_progress_term_as_its_learner_does():
    """Potential-based shaping needs PPO's gamma in the progress term: both come from algo.gamma, once."""
    from prompted_explore.run.builders import build_gate, build_gate_env, gate_config

    cfg = _compose(["experiment=llm_sac_ppo_gate", "algo.gamma=0.97"])

    class NoLowLevel:
        def predict(self, obs, deterministic=True):
            raise AssertionError("not stepped here")

    env = build_gate_env(cfg, NoLowLevel(), gate_config(cfg), mixer=None)
    assert env.gamma == build_gate(cfg, env).gamma == 0.97
