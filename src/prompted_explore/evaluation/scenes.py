"""Run a policy over a directory of scene files and report success per occlusion level.

    python -m prompted_explore.evaluation.scenes --scenes experiments/scenes --policy heuristic
    python -m prompted_explore.evaluation.scenes --policy outputs/runs/<run>/model.zip \
        --env-config outputs/runs/<run>/config.yaml     # a trained model, in the env it was trained in

``--env-config`` takes a run's ``config.yaml`` (its ``env`` key) or an env file such as
``conf/env/push_grasp.yaml`` (the default when it exists under the working directory): a model
trained with target-relative actions or scaled observations must be evaluated in that env.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS, Scene, load_scene_dir, scene_occlusion
from prompted_explore.evaluation.policies import Policy, make_policy


def run_episode(env: PushGraspEnv, policy: Policy, seed: int, scene: Scene | None = None, occlusion: str | None = None) -> dict:
    options = {"scene": scene} if scene is not None else ({"occlusion": occlusion} if occlusion else None)
    obs, info = env.reset(seed=seed, options=options)
    level = info["initial_occlusion"]
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        total += reward
        steps += 1
        if terminated or truncated:
            break
    c = info["counters"]
    return {
        "scene": info["scene"],
        "occlusion": level,
        "success": bool(info["success"]),
        "steps": steps,
        "return": total,
        "pushes": c["pushes"],
        "grasps": c["grasps"],
    }


def summarize(rows: list[dict]) -> dict:
    def block(rs: list[dict]) -> dict:
        ok = [r for r in rs if r["success"]]
        return {
            "episodes": len(rs),
            "success_rate": len(ok) / len(rs) if rs else float("nan"),
            "avg_steps": float(np.mean([r["steps"] for r in ok])) if ok else float("nan"),
            "pushes": int(sum(r["pushes"] for r in rs)),
            "grasps": int(sum(r["grasps"] for r in rs)),
        }

    out = {"all": block(rows)}
    for level in LEVELS:
        rs = [r for r in rows if r["occlusion"] == level]
        if rs:
            out[level] = block(rs)
    return out


def evaluate_scenes(policy: Policy, scenes: list[Scene], seed: int = 0, env: PushGraspEnv | None = None) -> tuple[list[dict], dict]:
    env = env or PushGraspEnv()
    rows = [run_episode(env, policy, seed + i, scene=s) for i, s in enumerate(scenes)]
    return rows, summarize(rows)


DEFAULT_ENV_CONFIG = Path("conf/env/push_grasp.yaml")


def load_env_config(path: Path | None) -> dict:
    """The env settings of a run's config.yaml or of an env file; {} (library defaults) when None."""
    import yaml

    if path is None:
        return {}
    data = yaml.safe_load(Path(path).read_text()) or {}
    data = data.get("env", data) if isinstance(data, dict) else data
    if not isinstance(data, dict) or "defaults" in data:
        raise ValueError(f"{path}: not an env config (a run's config.yaml or a file like conf/env/push_grasp.yaml "
                         "without a defaults list)")
    return data


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default="experiments/scenes", help="directory of scene files (searched recursively)")
    ap.add_argument("--policy", default="heuristic", help="'random', 'heuristic' or a path to an SB3 model .zip")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--env-config", type=Path, default=DEFAULT_ENV_CONFIG if DEFAULT_ENV_CONFIG.exists() else None,
                    help="a run's config.yaml or an env yaml (default: conf/env/push_grasp.yaml when present)")
    ap.add_argument("--csv", type=Path, help="write per-episode rows here")
    ap.add_argument("--json", action="store_true", help="print the summary as one JSON line last")
    args = ap.parse_args(argv)
    scenes = load_scene_dir(args.scenes)
    for s in scenes:
        if s.occlusion is None:
            object.__setattr__(s, "occlusion", scene_occlusion(s))
    env_cfg = load_env_config(args.env_config)
    env_cfg["scene_files"] = []
    env = PushGraspEnv(config=env_cfg)
    rows, summary = evaluate_scenes(make_policy(args.policy, args.seed, env.encode_primitive), scenes, args.seed, env)
    if args.csv:
        args.csv.parent.mkdir(parents=True, exist_ok=True)
        with args.csv.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    print("| level | episodes | success | avg steps (successful) | pushes | grasps |")
    print("|---|---|---|---|---|---|")
    for key, s in summary.items():
        print(f"| {key} | {s['episodes']} | {s['success_rate']:.2f} | {s['avg_steps']:.2f} | {s['pushes']} | {s['grasps']} |")
    if args.json:
        print(json.dumps({"policy": args.policy, **summary}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
