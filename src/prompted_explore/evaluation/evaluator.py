"""Deterministic evaluation of a policy: LLM off, unshaped task reward, seeded held-out scenes and
the shipped scene files; success rate, average primitives per successful episode and push/grasp
counts, overall and per occlusion level (the grasp-bias diagnosis)."""

from __future__ import annotations

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS, Scene
from prompted_explore.evaluation.policies import Policy
from prompted_explore.evaluation.scenes import run_episode, summarize


def evaluate_policy(policy: Policy, env: PushGraspEnv, episodes: int, seed: int, seed_offset: int,
                    scenes: list[Scene] = ()) -> tuple[dict, list[dict]]:
    """``episodes`` seeded episodes (seed ``seed_offset + 10,000 x seed + i``, levels in turn), then each scene
    file once. ``seed_offset`` is the evaluation set's (conf/eval_set/): training resets never reach it."""
    rows = []
    for i in range(episodes):
        level = LEVELS[i % len(LEVELS)]
        rows.append(run_episode(env, policy, seed_offset + seed * 10_000 + i, occlusion=level))
    for j, scene in enumerate(scenes):
        row = run_episode(env, policy, seed_offset + j, scene=scene)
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
