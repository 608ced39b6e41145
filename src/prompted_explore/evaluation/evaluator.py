"""Deterministic evaluation of a policy: LLM off, unshaped task reward, seeded held-out scenes and
the shipped scene files; success rate, average primitives per successful episode and push/grasp
counts, overall and per occlusion level (the grasp-bias diagnosis)."""

from __future__ import annotations

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS, Scene
from prompted_explore.evaluation.policies import Policy
from prompted_explore.evaluation.scenes import run_episode, summarize

EVAL_SEED_OFFSET = 1_000_003  # held-out: training resets never use seeds this large


def evaluate_policy(policy: Policy, env: PushGraspEnv, episodes: int, seed: int, scenes: list[Scene] = ()) -> tuple[dict, list[dict]]:
    rows = []
    for i in range(episodes):
        level = LEVELS[i % len(LEVELS)]
        rows.append(run_episode(env, policy, EVAL_SEED_OFFSET + seed * 10_000 + i, occlusion=level))
    for j, scene in enumerate(scenes):
        row = run_episode(env, policy, EVAL_SEED_OFFSET + j, scene=scene)
        row["scene_file"] = True
        rows.append(row)
    return summarize(rows), rows


def metrics_from_summary(summary: dict, prefix: str = "eval") -> dict[str, float]:
    out = {
        f"{prefix}/success_rate": summary["all"]["success_rate"],
        f"{prefix}/pushes": summary["all"]["pushes"],
        f"{prefix}/grasps": summary["all"]["grasps"],
    }
    if summary["all"]["avg_steps"] == summary["all"]["avg_steps"]:  # not NaN
        out[f"{prefix}/avg_steps"] = summary["all"]["avg_steps"]
    for level in LEVELS:
        if level in summary:
            out[f"{prefix}/success_rate/{level}"] = summary[level]["success_rate"]
            out[f"{prefix}/pushes/{level}"] = summary[level]["pushes"]
            out[f"{prefix}/grasps/{level}"] = summary[level]["grasps"]
    return out
