"""The reference policies on the held-out set with the frozen commit's code (6c88b9e), to check that the 5521e7a run
of ``experiments/reference_policies.py --eval-set heldout`` measured what the confirmation's runs were evaluated on
(the frozen ``reference_policies.py`` has no ``--eval-set``). Run from the frozen worktree, with its install:

    cd /work/confirm && PYTHONPATH=/work/confirm/src /work/confirm-venv/bin/python \
        /work/main/experiments/scripts/confirm_reference/frozen_check.py

Writes /work/frozen_ref/reference_runs_frozen.csv (copied to experiments/results/confirm_reference/).
"""

import prompted_explore  # noqa: F401  (first: the CPU pin)

# isort: split
import sys
from pathlib import Path

import pandas as pd
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra

sys.path.insert(0, "/work/confirm/experiments")
from prompted_explore.config_schema import register  # noqa: E402  (at 6c88b9e it lived there)

from gate_calibration import ROOT  # noqa: E402  (the frozen worktree's)
from prompted_explore.envs.scene import load_scene_dir  # noqa: E402
from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary  # noqa: E402
from prompted_explore.evaluation.policies import make_policy  # noqa: E402
from prompted_explore.run.builders import build_env  # noqa: E402

OUT = Path("/work/frozen_ref/reference_runs_frozen.csv")


def heldout_config(seed: int):
    register()
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=["experiment=llm_sac_ppo_gate", f"seed={seed}", "budget=paper",
                                          "eval_set=heldout", f"paths.root={ROOT}"])
    GlobalHydra.instance().clear()
    return cfg


def evaluate(policy_name: str, seed: int) -> dict:
    cfg = heldout_config(seed)
    env = build_env(cfg, training=False)
    scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
    policy = make_policy(policy_name, seed=seed, encode=env.encode_primitive)
    summary, rows = evaluate_policy(policy, env, cfg.budget.final_eval_episodes, seed, cfg.eval_set.seed_offset, scenes)
    env.close()
    return {"policy": policy_name, "seed": seed, "episodes": len(rows), "eval_scenes": str(cfg.paths.eval_scenes),
            **metrics_from_summary(summary, "final")}


if __name__ == "__main__":
    OUT.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame([evaluate(p, s) for p in ("heuristic", "random") for s in (5, 6, 7, 8, 9)]).to_csv(OUT, index=False)
