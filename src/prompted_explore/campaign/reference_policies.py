"""Reference rows for Table I: the geometric heuristic and the uniform-random policy, no learning, on
the very final evaluation a paper-scale run of each seed gets (200 seeded scenes from that seed's
held-out range + the 36 scene files; LLM off, unshaped task reward: ``evaluation.evaluator``).

The heuristic is the rule whose candidates the compact prompt hands the LLM, so a learned row below it
has not surpassed its own guide (issue 25).

    python -m prompted_explore.campaign.reference_policies [--seeds 0 1 2 3 4] [--out experiments/results/reference_policies]
    python -m prompted_explore.campaign.reference_policies --seeds 5 6 7 8 9 --eval-set heldout --out experiments/results/confirmation/reference_policies

Writes reference_runs.csv (one row per policy and seed, final/* metrics), reference.md (mean ± 95 % CI
over seeds, per level) and meta.json.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import sys
import time
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.table import LEVELS, mean_ci  # noqa: E402
from prompted_explore.campaign.gate_calibration import ROOT, paper_config  # noqa: E402
from prompted_explore.core.run_environment import write_meta  # noqa: E402
from prompted_explore.envs.scene import load_scene_dir  # noqa: E402
from prompted_explore.evaluation.evaluator import evaluate_policy, metrics_from_summary  # noqa: E402
from prompted_explore.evaluation.policies import make_policy  # noqa: E402
from prompted_explore.run.builders import build_env  # noqa: E402

POLICIES = ("heuristic", "random")


def evaluate(policy_name: str, seed: int, eval_set: str = "tuned") -> dict:
    cfg = paper_config(seed, (f"eval_set={eval_set}",))
    env = build_env(cfg, training=False)
    scenes = load_scene_dir(Path(cfg.paths.eval_scenes)) if cfg.budget.eval_scene_files else []
    policy = make_policy(policy_name, seed=seed, encode=env.encode_primitive)
    summary, rows = evaluate_policy(policy, env, cfg.budget.final_eval_episodes, seed, cfg.eval_set.seed_offset, scenes)
    env.close()
    return {"policy": policy_name, "seed": seed, "eval_set": eval_set, "episodes": len(rows),
            **metrics_from_summary(summary, "final")}


def markdown(df: pd.DataFrame) -> str:
    cols = ["final/success_rate", *(f"final/success_rate/{lv}" for lv in LEVELS), "final/avg_steps"]
    lines = ["| policy | seeds | success % (mean ± 95 % CI) | low | medium | high | avg steps |", "|---|---|---|---|---|---|---|"]
    for name, g in df.groupby("policy", sort=False):
        m, h, _ = mean_ci(g[cols[0]].tolist())
        cells = [f"{100 * m:.1f}" + ("" if h != h else f" ± {100 * h:.1f}")]
        cells += [f"{100 * g[c].mean():.1f}" for c in cols[1:-1]] + [f"{g[cols[-1]].mean():.2f}"]
        lines.append(f"| {name} (no learning) | {len(g)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    ap.add_argument("--eval-set", choices=("tuned", "heldout"), default="tuned", help="conf/eval_set/")
    ap.add_argument("--out", type=Path, default=ROOT / "experiments" / "results" / "reference_policies")
    args = ap.parse_args()
    t0 = time.time()
    df = pd.DataFrame([evaluate(p, s, args.eval_set) for p in POLICIES for s in args.seeds])
    args.out.mkdir(parents=True, exist_ok=True)
    df.to_csv(args.out / "reference_runs.csv", index=False)
    text = markdown(df)
    (args.out / "reference.md").write_text(text + "\n")
    write_meta(args.out, "python -m prompted_explore.campaign.reference_policies " + " ".join(sys.argv[1:]), ROOT,
               wall_time_s=round(time.time() - t0, 1), seeds=args.seeds, status="current")
    print(text)


if __name__ == "__main__":
    main()
