"""Would the validator refuse the grounded candidates the compact prompt offers? (issue 13)

    python experiments/check_candidates.py [--episodes 60] [--seed 1000]

Walks seeded episodes of uniformly random primitives in the training action frame (conf/env/push_grasp.yaml)
and, in every state with a target, checks (1) the geometric candidates as the heuristic computes them —
the first push candidate, and each grasp's yaw before it is wrapped into the jaw's [-pi/2, pi/2] — and
(2) the candidates as the prompt shows them (rounded, filtered), which must all pass. Prints one JSON line.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import math
from collections import Counter
from pathlib import Path

import numpy as np
import yaml

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.guidance.contract import parse_answer
from prompted_explore.guidance.heuristic import push_candidates
from prompted_explore.guidance.prompt import render_compact
from prompted_explore.guidance.validator import Validator

ENV = Path(__file__).resolve().parents[1] / "conf" / "env" / "push_grasp.yaml"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--episodes", type=int, default=60)
    ap.add_argument("--seed", type=int, default=1000)
    args = ap.parse_args()
    env, check, rng = PushGraspEnv(config=yaml.safe_load(ENV.read_text())), Validator(), np.random.default_rng(args.seed)
    counts: Counter = Counter()
    for ep in range(args.episodes):
        _, info = env.reset(seed=args.seed + ep)
        for _ in range(6):
            ab = info["abstraction"]
            if ab["target"] is None:
                break
            counts["states"] += 1
            pushes = push_candidates(ab)
            if pushes:
                counts["push_candidates"] += 1
                verdict = check.check(pushes[0], ab)
                if not verdict.valid:
                    counts[f"push_refused/{verdict.rule}"] += 1
            t = ab["target"]
            yaws = list(t["free_grasp_yaws"])
            if not yaws:  # boxed in: the fallback grasp's yaw is a side's normal (heuristic.fallback_grasp)
                sides = t["sides"]
                yaws = [sides[int(np.argmax([min(sides[a]["gap"], sides[a + 2]["gap"]) for a in (0, 1)]))]["normal_yaw"]]
            counts["grasp_yaw_outside_range_unwrapped"] += any(abs(y) > math.pi / 2 + 1e-9 for y in yaws)
            for line in render_compact(ab).splitlines()[1:]:
                shown = line.split(": ", 1)[1]
                if shown != "none":
                    counts["shown"] += 1
                    counts["shown_refused"] += not check.check(parse_answer(shown), ab).valid
            _, _, term, trunc, info = env.step(rng.uniform(-1, 1, 9).astype(np.float32))
            if term or trunc:
                break
    env.close()
    print(json.dumps(dict(counts)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
