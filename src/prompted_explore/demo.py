"""Render one episode of PushGrasp-v0 to a GIF (the main job until the training app lands).

    python -m prompted_explore.demo [--policy heuristic|random|model.zip] [--occlusion high] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.rendering import record_episode
from prompted_explore.evaluation.policies import make_policy


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--policy", default="heuristic")
    ap.add_argument("--occlusion", choices=["low", "medium", "high"], default="high")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("outputs/demo/episode.gif"))
    args = ap.parse_args(argv)
    env = PushGraspEnv(render_mode="rgb_array", render_width=480, render_height=360)
    result = record_episode(env, make_policy(args.policy, args.seed), args.out, seed=args.seed, options={"occlusion": args.occlusion})
    env.close()
    print(json.dumps({"policy": args.policy, "occlusion": args.occlusion, "seed": args.seed, **result}))
    return result


if __name__ == "__main__":
    main()
