"""The PPO gate against the SAC low level it starts from, side by side (issue 12's gate point).

For each low level (a SAC ``.zip``: the paper-scale runs' SAC-phase snapshots at the gate's phase
boundary) this evaluates the low level *alone* with the final-evaluation protocol of a run of that
seed (deterministic, LLM off, ``budget.final_eval_episodes`` seeded scenes plus the shipped scene
files — the very episodes a gate run of that seed is finally evaluated on), then reads the gate runs
trained over it from an MLflow store and prints, per gate variant and seed: the low level's success,
the gate's final success and their difference, the gate's lowest periodic evaluation, and both
policies' per-episode grasp rate (what the gate's dual ascent constrains).

    python -m prompted_explore.campaign.gate_calibration --store sqlite:///outputs/gatecal/mlflow.db \\
        --low-level 0=low/sac_shaping_seed0.zip 1=low/sac_shaping_seed1.zip --out results/archive/calibration/gate

The gate runs are the ones whose ``gate.low_level`` parameter names one of the given files.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
from pathlib import Path

import pandas as pd

from prompted_explore.core.project import ROOT
from prompted_explore.core.run_files import FINAL_EVAL
from prompted_explore.envs.scene import load_scene_dir
from prompted_explore.evaluation.evaluator import evaluate_policy
from prompted_explore.evaluation.policies import sb3_policy
from prompted_explore.run.builders import build_env


def paper_config(seed: int, overrides: tuple[str, ...] = ()):
    """The config of a paper-scale gate run of this seed (its evaluation env and scene files)."""
    from prompted_explore.run.config_compose import compose_train

    return compose_train(["experiment=llm_sac_ppo_gate", f"seed={seed}", "budget=paper", f"paths.root={ROOT}", *overrides])


def grasp_rate(rows: pd.DataFrame) -> float:
    """Mean over episodes of grasps / primitives (the quantity the gate's dual ascent holds)."""
    return float((rows.grasps / (rows.grasps + rows.pushes).clip(lower=1)).mean())


def evaluate_low_level(path: Path, seed: int) -> dict:
    """The low level alone on the final evaluation of a paper-scale run with this seed."""
    cfg = paper_config(seed)
    env = build_env(cfg, training=False)
    scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
    summary, rows = evaluate_policy(sb3_policy(path), env, cfg.budget.final_eval_episodes, seed,
                                    cfg.eval_set.seed_offset, scenes)
    env.close()
    df = pd.DataFrame(rows)
    return {"success": summary["all"]["success_rate"], "grasp_rate": grasp_rate(df),
            "pushes": int(df.pushes.sum()), "grasps": int(df.grasps.sum()), "episodes": len(df)}


def gate_runs(store: str, low_levels: dict[int, Path]) -> pd.DataFrame:
    """One row per finished gate run over one of the low levels: its variant, final metrics, eval curve."""
    import mlflow

    client = mlflow.tracking.MlflowClient(tracking_uri=store)
    exp = client.get_experiment_by_name("prompted-explore")
    out = []
    by_path = {str(p): s for s, p in low_levels.items()}
    for run in client.search_runs([exp.experiment_id], "attributes.status = 'FINISHED'"):
        params = run.data.params
        seed = by_path.get(params.get("gate.low_level", ""))
        if seed is None or "final/success_rate" not in run.data.metrics:
            continue
        curve = [m.value for m in client.get_metric_history(run.info.run_id, "eval/success_rate")
                 if m.step < run.data.metrics.get("time/total_timesteps", 1e12) + 1]
        final_eval = Path(client.download_artifacts(run.info.run_id, FINAL_EVAL))
        out.append({"variant": f"{params.get('gate.name')} p={params.get('gate.mode_prior')} "
                               f"t={params.get('gate.target_grasp_rate')}",
                    "seed": seed, "gate_success": run.data.metrics["final/success_rate"],
                    "gate_min_eval": min(curve) if curve else float("nan"),
                    "gate_grasp_rate": grasp_rate(pd.read_csv(final_eval)),
                    "gate_pushes": run.data.metrics.get("final/pushes"),
                    "gate_grasps": run.data.metrics.get("final/grasps"), "run_id": run.info.run_id})
    return pd.DataFrame(out)


def markdown(t: pd.DataFrame) -> str:
    """A Markdown table, floats to three decimals (no extra dependency)."""
    def cell(v) -> str:
        return f"{v:.3f}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(t.columns) + " |", "|" + "---|" * len(t.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in t.itertuples(index=False)]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--store", required=True, help="the MLflow store holding the gate runs")
    ap.add_argument("--low-level", nargs="+", required=True, metavar="SEED=ZIP")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    low = {int(s): Path(p).resolve() for s, p in (item.split("=", 1) for item in args.low_level)}
    args.out.mkdir(parents=True, exist_ok=True)
    cache = args.out / "low_levels.json"
    known = json.loads(cache.read_text()) if cache.exists() else {}
    for seed, path in low.items():
        if str(path) not in known:
            known[str(path)] = {"seed": seed, **evaluate_low_level(path, seed)}
            cache.write_text(json.dumps(known, indent=1))
    runs = gate_runs(args.store, low)
    base = pd.DataFrame([{"seed": v["seed"], "low_level": Path(k).name, "low_success": v["success"],
                          "low_grasp_rate": v["grasp_rate"]} for k, v in known.items() if Path(k) in low.values()])
    table = runs.merge(base, on="seed").sort_values(["variant", "seed"])
    table["gate_minus_low"] = table.gate_success - table.low_success
    cols = ["variant", "seed", "low_level", "low_success", "gate_success", "gate_minus_low", "gate_min_eval",
            "low_grasp_rate", "gate_grasp_rate", "gate_pushes", "gate_grasps", "run_id"]
    table[cols].to_csv(args.out / "gate_vs_low_level.csv", index=False)
    text = markdown(table[cols[:-1]])
    (args.out / "gate_vs_low_level.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
