"""Fingerprints of short runs, one per shape a run can take (guided SAC, SAC phase + gate, a gate over a
given low level): every metric MLflow holds except wall-clock figures, the final result and the
action counts. ``tests/test_run_fingerprint.py`` compares a fresh run with the committed
``tests/fingerprints/<numeric domain>.json``, so a refactor of the run orchestration that changes what a seed
produces fails loudly. The bits are the same within a numeric domain (``cpu_pin.numeric_domain``: the pin level,
the CPU vendor, outside Intel MKL's ISA), not across: an AMD EPYC gives other fingerprints than an Intel Xeon
under the same pin (MKL ignores ``MKL_CBWR`` on AMD; docs/reproducibility.md), so each domain has its own file,
made on a CPU of that domain. After an *intended* change of behaviour regenerate this domain's file (and every
other domain's on such a CPU), and say so in the commit:

    python tests/run_fingerprint.py --write
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from prompted_explore.run.config_compose import compose_train, with_paths

DIR = Path(__file__).with_name("fingerprints")


def committed_file(domain: str | None = None) -> Path:
    """The committed fingerprints of ``domain`` (this process's numeric domain by default)."""
    from prompted_explore.core.cpu_pin import numeric_domain

    return DIR / f"{domain or numeric_domain()}.json"


TINY = ["budget=quick", "budget.total_steps=240", "budget.eval_every=60", "budget.eval_episodes=2",
        "budget.final_eval_episodes=3", "budget.checkpoint_every=120", "algo.learning_starts=40", "algo.batch_size=32",
        "logger.log_every=60", "logger.progress_bar=false", "logger.gif=false"]
GATE = ["experiment=llm_sac_ppo_gate", "gate=ppo_uniform", "proposer=heuristic", "algo.ppo.n_steps=64",
        "algo.ppo.batch_size=32", "gate.low_level_fraction=0.5"]  # ppo_uniform: the gate the first three were made with
# name -> overrides; "{low_level}" is the gate run's own trained low level
SHAPES = {
    "guided_sac": ["experiment=heuristic_sac_shaping", "guidance.t_guide=100"],
    "sac_then_gate": [*GATE, "guidance.t_guide=100"],
    "gate_over_a_given_low_level": [*GATE, "guidance=off", "gate.low_level={low_level}"],
    # gate=ppo (the mode prior and the relative dual target), added at 19594ca+
    "gate_with_mode_prior": [*(o for o in GATE if o != "gate=ppo_uniform"), "guidance.t_guide=100"],
}
TIMING = ("perf/", "time/fps", "time/time_elapsed")  # wall-clock figures differ between any two runs


def _cfg(overrides: list[str], tmp: Path, name: str):
    return with_paths(compose_train([*TINY, *overrides]), tmp / name, tmp / "proposal_cache.sqlite", f"sqlite:///{tmp}/mlflow.db")


def _value(v: float) -> float | str:
    return v if math.isfinite(v) else str(v)  # JSON has no NaN


def fingerprint(client, result: dict) -> dict:
    run_id = result["run_id"]
    keys = sorted(k for k in client.get_run(run_id).data.metrics if not k.startswith(TIMING))
    return {
        "metrics": {k: sorted([m.step, _value(m.value)] for m in client.get_metric_history(run_id, k)) for k in keys},
        "success_rate": result["success_rate"], "avg_steps": _value(result["avg_steps"]),
        "action_sources": dict(sorted(result["action_sources"].items())),
    }


def run_all(tmp: Path, shapes: list[str] | None = None, runtime: dict | None = None) -> dict:
    """Every shape's fingerprint (or those in ``shapes``); ``runtime`` receives each run's ``runtime.*``
    tags (the environment it ran in: run_environment), which the fingerprint leaves out."""
    import mlflow

    from prompted_explore.train import train

    out = {}
    for name, overrides in SHAPES.items():
        if shapes is not None and name not in shapes:
            continue
        over = [o.replace("{low_level}", str(tmp / "sac_then_gate" / "low_level.zip")) for o in overrides]
        result = train(_cfg(over, tmp, name))
        client = mlflow.tracking.MlflowClient(tracking_uri=f"sqlite:///{tmp}/mlflow.db")
        out[name] = fingerprint(client, result)
        if runtime is not None:
            runtime[name] = {k: v for k, v in client.get_run(result["run_id"]).data.tags.items() if k.startswith("runtime.")}
    return out


if __name__ == "__main__":
    import tempfile

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true", help="rewrite this CPU's numeric domain's fingerprints/<domain>.json")
    ap.add_argument("--shape", action="append", choices=sorted(SHAPES), help="only these shapes (repeatable)")
    ap.add_argument("--out", type=Path, help="write the fingerprints to this file (stdout also carries the runs' lines)")
    args = ap.parse_args()
    if args.write and args.shape:
        ap.error("--write regenerates every shape")
    runtime: dict = {}
    with tempfile.TemporaryDirectory() as d:
        prints = run_all(Path(d), args.shape, runtime)
    text = json.dumps(prints, indent=1, sort_keys=True) + "\n"
    if args.out:
        args.out.write_text(json.dumps({"fingerprints": prints, "runtime": runtime}, indent=1, sort_keys=True) + "\n")
    elif args.write:
        committed_file().write_text(text)
        print(f"wrote {committed_file()}")
    else:
        print(text)
