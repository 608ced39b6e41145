# Run from the frozen worktree: cd /work/confirm && PYTHONPATH=/work/confirm/src /work/confirm-venv/bin/python <this file>
"""The reference policies on the held-out set with the frozen commit's code (6c88b9e), to check that the
5521e7a run of experiments/reference_policies.py --eval-set heldout measured the same thing."""
import prompted_explore  # noqa: F401
import sys, json
from pathlib import Path
sys.path.insert(0, "/work/confirm/experiments")
import pandas as pd
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from prompted_explore.config_schema import register
from gate_calibration import ROOT
from prompted_explore.envs.scene import load_scene_dir
from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary
from prompted_explore.evaluation.policies import make_policy
from prompted_explore.run.builders import build_env

def cfg_for(seed):
    register(); GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=["experiment=llm_sac_ppo_gate", f"seed={seed}", "budget=paper", "eval_set=heldout", f"paths.root={ROOT}"])
    GlobalHydra.instance().clear(); return cfg

rows = []
for p in ("heuristic", "random"):
    for s in (5, 6, 7, 8, 9):
        cfg = cfg_for(s)
        env = build_env(cfg, training=False)
        scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
        pol = make_policy(p, seed=s, encode=env.encode_primitive)
        summary, r = evaluate_policy(pol, env, cfg.budget.final_eval_episodes, s, cfg.eval_set.seed_offset, scenes)
        env.close()
        rows.append({"policy": p, "seed": s, "episodes": len(r), "eval_scenes": str(cfg.paths.eval_scenes), **metrics_from_summary(summary, "final")})
        print(rows[-1]["policy"], s, rows[-1]["final/success_rate"], flush=True)
pd.DataFrame(rows).to_csv("/work/frozen_ref/reference_runs_frozen.csv", index=False)
