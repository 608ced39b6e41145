"""Real Hydra multiruns of the training app for tests: the tiny budget that makes a job take seconds,
one sweep run as a subprocess on any launcher, and its runs read back from the MLflow store."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

TINY_BUDGET = {"budget": "quick", "budget.total_steps": 120, "budget.eval_every": 0, "budget.final_eval_episodes": 2,
               "budget.checkpoint_every": 0, "algo.learning_starts": 50, "algo.batch_size": 16,
               "logger.progress_bar": "false", "logger.gif": "false"}


def tiny_budget(**changes: object) -> list[str]:
    """The tiny budget as overrides; ``changes`` replace keys (dots as '__': budget__eval_every=60)."""
    budget = {**TINY_BUDGET, **{k.replace("__", "."): v for k, v in changes.items()}}
    return [f"{k}={v}" for k, v in budget.items()]


def run_sweep(cwd: Path, overrides: list[str], env: dict[str, str] | None = None,
              timeout: float = 900, expect_failure: bool = False) -> subprocess.CompletedProcess:
    """``python -m prompted_explore.train -m ...`` in ``cwd`` (sweep folder ``cwd/sweep``); fails the
    test with the command's stderr unless it exits 0 (or, ``expect_failure``, unless it exits non-zero)."""
    Path(cwd).mkdir(parents=True, exist_ok=True)
    args = [sys.executable, "-m", "prompted_explore.train", "-m", *overrides, f"hydra.sweep.dir={cwd}/sweep"]
    done = subprocess.run(args, cwd=cwd, env={**os.environ, **(env or {})}, capture_output=True, text=True,
                          timeout=timeout)
    if expect_failure:
        assert done.returncode != 0, "the sweep exited 0:\n" + done.stderr[-4000:]
    else:
        assert done.returncode == 0, done.stderr[-4000:]
    return done


def store_runs(uri: str, experiment: str = "prompted-explore") -> list:
    """Every run of ``experiment`` in the store at ``uri``."""
    import mlflow

    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    return client.search_runs([client.get_experiment_by_name(experiment).experiment_id])
