"""What a trained policy does in high-occlusion scenes, primitive by primitive.

Loads a run's ``config.yaml`` and ``model.zip`` (its output folder, or the MLflow artifacts of the run)
and plays ``n`` seeded high scenes (seeds 50000+) deterministically in that run's env. Each primitive is
printed as G (grasp) or P (push), ``b`` when the guarded descent was blocked above the grasp height,
``a`` when the grasp was aborted there, ``o`` when a non-target block was lifted, then ``m<k>``: k blocks
moved by more than 1 cm. Run: ``python experiments/diagnostics/high_pocket_trace.py <run dir> 15``.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import collections
import sys

from omegaconf import OmegaConf

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.evaluation.policies import sb3_policy


def tag(out: dict) -> str:
    t = out["primitive"][0].upper()
    if out["primitive"] == "grasp":
        t += "b" * bool(out["descent_blocked"]) + "a" * bool(out.get("grasp_aborted", False)) + "o" * (out["held_other"] is not None)
    return t + f"m{len(out['blocks_moved'])}"


def main(run_dir: str, n: int) -> None:
    cfg = OmegaConf.load(f"{run_dir}/config.yaml")
    env = PushGraspEnv(config=OmegaConf.to_container(cfg.env, resolve=True))
    policy = sb3_policy(f"{run_dir}/model.zip")
    counts = collections.Counter()
    for ep in range(n):
        obs, info = env.reset(seed=50_000 + ep, options={"occlusion": "high"})
        seq = []
        for _ in range(env.cfg.task.max_primitives):
            obs, _, term, trunc, info = env.step(policy(obs, info))
            out = info["outcome"]
            seq.append(tag(out))
            counts[out["primitive"]] += 1
            counts["grasp_descent_blocked"] += bool(out["primitive"] == "grasp" and out["descent_blocked"])
            counts[f"{out['primitive']}_moved_blocks"] += bool(out["blocks_moved"])
            if term or trunc:
                break
        counts["success"] += bool(info["success"])
        print(ep, bool(info["success"]), " ".join(seq))
    print(dict(counts))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 15)
