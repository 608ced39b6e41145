"""Sweeps on real cluster engines (issue 15.1, 15.2): a Ray cluster started on 127.0.0.1 and attached
to as a user attaches to theirs, and submitit's local executor (the SLURM launcher's twin), every job
logging over HTTP to a real ``mlflow server``. Each job must be a child of its sweep's one parent run,
and its evaluation must equal that of the same (method, seed, T_guide) job under joblib: a launcher
changes where a job runs, never what it computes."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from clusters import numpy_saw_the_pin, ray_cluster
from servers import mlflow_server
from sweeps import run_sweep, store_runs, tiny_budget

# a guided method (proposals inside a window) at a small window, two seeds: a 2-job sweep of seconds
JOBS = ["experiment=heuristic_sac_shaping", "guidance.t_guide=60", "seed=0,1"]
BUDGET = tiny_budget(budget__eval_every=60, budget__eval_episodes=2)
JOBLIB = ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]
RAY = ["hydra/launcher=ray", "hydra.launcher.ray.remote.num_cpus=1"]  # both jobs at once on the 2-CPU cluster
SUBMITIT = ["hydra/launcher=slurm_local", "hydra.launcher.cpus_per_task=1", "hydra.launcher.mem_gb=2"]


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """One tracking server for the module's sweeps (each in its own experiment), as on a cluster."""
    with mlflow_server(tmp_path_factory.mktemp("mlflow")) as uri:
        yield uri


def _sweep_on(folder: Path, launcher: list[str], uri: str, experiment: str, jobs: list[str] = JOBS,
              env: dict[str, str] | None = None) -> list:
    """Run the sweep on ``launcher`` into ``experiment`` of the store; returns the children of its parent."""
    run_sweep(folder, [*jobs, *launcher, *BUDGET, f"logger.tracking_uri={uri}", f"logger.experiment={experiment}"], env)
    return _family(store_runs(uri, experiment))


def _family(runs: list) -> list:
    """The children of the sweep's one parent run, checked: every other run of the experiment is one."""
    parents = [r for r in runs if r.data.tags.get("sweep") == "true"]
    assert len(parents) == 1, [r.info.run_name for r in runs]
    parent = parents[0]
    children = [r for r in runs if r.info.run_id != parent.info.run_id]
    assert children and all(c.data.tags.get("mlflow.parentRunId") == parent.info.run_id for c in children), \
        [(c.info.run_name, c.data.tags.get("mlflow.parentRunId")) for c in children]
    assert all(c.info.status == "FINISHED" for c in children)
    assert parent.info.status == "FINISHED"  # the callback closed it after the last job
    return children


def _evaluation(uri: str, run) -> dict:
    """What no launcher may change: the evaluation curve, every final/* metric, the config's identity."""
    import mlflow

    history = mlflow.tracking.MlflowClient(tracking_uri=uri).get_metric_history(run.info.run_id, "eval/success_rate")
    return {"eval/success_rate": sorted((m.step, m.value) for m in history),
            "final": {k: v for k, v in run.data.metrics.items() if k.startswith("final/")},
            "config_hash": run.data.tags["config_hash"]}


def _by_job(uri: str, children: list) -> dict[tuple[str, str, str], dict]:
    """Each child's evaluation under its (method, seed, T_guide)."""
    out = {}
    for c in children:
        key = (c.data.tags["method"], c.data.tags["seed"], c.data.params["guidance.t_guide"])
        assert key not in out, key
        out[key] = _evaluation(uri, c)
    return out


@pytest.fixture(scope="module")
def joblib_jobs(server: str, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The reference: the same sweep on the joblib launcher, into the same server."""
    children = _sweep_on(tmp_path_factory.mktemp("joblib"), JOBLIB, server, "joblib")
    jobs = _by_job(server, children)
    assert set(jobs) == {("heuristic_sac_shaping", s, "60") for s in ("0", "1")}
    assert all(len(j["eval/success_rate"]) == 2 and j["final"] for j in jobs.values())  # a curve to compare
    return jobs


def _ran_on_ray(cluster_log_dir: Path, children: list) -> None:
    """The jobs ran in the cluster's workers: each printed its run id there (Ray's worker logs)."""
    logs = "".join(p.read_text(errors="replace") for p in cluster_log_dir.glob("session_*/logs/worker-*.out"))
    for c in children:
        assert c.info.run_id in logs, f"run {c.info.run_name} ({c.info.run_id}) is in no Ray worker log"


@pytest.mark.slow
def test_a_ray_sweep_lands_children_under_one_parent_with_joblibs_metrics(tmp_path, server, joblib_jobs):
    with ray_cluster(tmp_path / "cluster") as cluster:
        children = _sweep_on(tmp_path, RAY, server, "ray", env=cluster.env)
        _ran_on_ray(cluster.temp, children)
    assert {c.data.tags["seed"] for c in children} == {"0", "1"}
    assert _by_job(server, children) == joblib_jobs


def test_ray_smoke_one_job_attaches_to_the_cluster_as_a_child(tmp_path):
    """The fast tier's Ray check: one job through hydra/launcher=ray on a cluster it did not start, a
    child of its sweep's parent (the parent id reaches a worker that never saw the launching process's
    environment). Into a SQLite file: a tracking server costs ~10 s of CPU more, which the fast
    tier cannot spare; the slow tests above log to one."""
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    with ray_cluster(tmp_path / "cluster") as cluster:
        children = _sweep_on(tmp_path, RAY, uri, "ray-smoke", jobs=["experiment=sac_sparse", "seed=4"],
                             env=cluster.env)
        _ran_on_ray(cluster.temp, children)
    assert [c.data.tags["seed"] for c in children] == ["4"]
    assert "final/success_rate" in children[0].data.metrics
    # the CPU pin reached a worker that never saw the launching process's environment (cpu_pin)
    from prompted_explore.core import cpu_pin

    tags = children[0].data.tags
    assert tags["runtime.cpu_pin"] == cpu_pin.level()
    if cpu_pin.enabled():
        assert tags["runtime.torch_cpu_capability"] == cpu_pin.pin()["ATEN_CPU_CAPABILITY"].upper()
        # the cluster was started without the pin and its workers import numpy before any job (issue 45): the job's
        # worker had the pin in its environment already then (Ray's runtime_env), on any CPU
        assert cpu_pin.pin()["NPY_DISABLE_CPU_FEATURES"] in numpy_saw_the_pin(tmp_path / "cluster")


@pytest.mark.slow
def test_a_submitit_sweep_lands_children_under_one_parent_with_joblibs_metrics(tmp_path, server, joblib_jobs):
    children = _sweep_on(tmp_path, SUBMITIT, server, "submitit")
    assert {c.data.tags["seed"] for c in children} == {"0", "1"}
    assert _by_job(server, children) == joblib_jobs
    for c in children:
        _in_submitit_layout(tmp_path / "sweep", c)


def _in_submitit_layout(sweep: Path, run) -> None:
    """The SLURM path's layout: Hydra's job folder under the sweep, named by the run, carries the
    submitit job id; that job's submitit folder holds its pickles and its log, where the job printed
    its run id (so that process ran it)."""
    from omegaconf import OmegaConf

    job_id = OmegaConf.load(sweep / run.info.run_name / ".hydra" / "hydra.yaml").hydra.job.id
    job = sweep / ".submitit" / str(job_id)
    assert (job / f"{job_id}_submitted.pkl").is_file() and (job / f"{job_id}_0_result.pkl").is_file()
    assert run.info.run_id in (job / f"{job_id}_0_log.out").read_text()


@pytest.mark.slow
def test_a_ray_sweep_with_a_failed_job_exits_non_zero_naming_it(tmp_path):
    """Issue 45.3 on Ray: the other job runs to its end, then the sweep exits non-zero naming the failed job and its
    error's first line, and its parent run ends FAILED (the job's report reaches the launching process as a tag on
    the parent run: a Ray worker need not share the sweep folder)."""
    from sweeps import store_runs

    broken = tmp_path / "broken.yaml"
    broken.write_text("format: not-a-scene\n")
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    with ray_cluster(tmp_path / "cluster") as cluster:
        done = run_sweep(tmp_path, ["experiment=sac_sparse", f"env.scene_files=[],[{broken}]", *RAY, *BUDGET,
                                    f"logger.tracking_uri={uri}", "logger.experiment=ray-fail"], cluster.env,
                         expect_failure=True)
    runs = store_runs(uri, "ray-fail")
    parent = next(r for r in runs if r.data.tags.get("sweep") == "true")
    children = sorted((r for r in runs if r.data.tags.get("mlflow.parentRunId")), key=lambda r: r.info.status)
    assert parent.info.status == "FAILED" and [c.info.status for c in children] == ["FAILED", "FINISHED"]
    assert "1 job(s) of the sweep failed" in done.stderr and "broken.yaml" in done.stderr
