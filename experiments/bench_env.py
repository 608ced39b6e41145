"""Benchmark PushGrasp-v0: primitives per second and physics steps per primitive, per occlusion level.

    python experiments/bench_env.py [--primitives 60] [--repeats 5] [--json]

One process, one core; uniform random actions (every action in [-1, 1]^9 is a valid primitive);
resets are included in the timing (a new seeded scene whenever an episode ends). Figures are the
median over repeats; the last line with --json is one JSON object.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

from prompted_explore.core.env_settings import env_settings
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS


def run(env: PushGraspEnv, level: str, n: int, seed: int) -> tuple[float, float, float]:
    rng = np.random.default_rng(seed)
    env.reset(seed=seed, options={"occlusion": level})
    steps0 = env.sim.steps
    t0 = time.perf_counter()
    grasps = 0
    for i in range(n):
        a = rng.uniform(-1, 1, 9)
        grasps += a[0] >= 0
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset(seed=seed * 1000 + i, options={"occlusion": level})
    dt = time.perf_counter() - t0
    return n / dt, (env.sim.steps - steps0) / n, grasps / n


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--primitives", type=int, default=60)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--env", default="push_grasp", help="a conf/env/ environment: push_grasp (the training default); figures recorded before 2026-12-17 used push_grasp_world, the then-bare PushGraspEnv()")
    args = ap.parse_args()
    env = PushGraspEnv(config=env_settings(args.env))
    run(env, "low", 5, 0)  # warm-up
    result: dict = {"levels": {}, "primitives": args.primitives, "repeats": args.repeats,
                    "machine": f"{platform.processor() or platform.machine()} / {os.cpu_count()} cores"}
    print(f"| level | primitives/s (median of {args.repeats}) | min | max | physics steps/primitive |")
    print("|---|---|---|---|---|")
    all_rates = []
    for level in LEVELS:
        runs = [run(env, level, args.primitives, seed=r + 1) for r in range(args.repeats)]
        rates = [r[0] for r in runs]
        all_rates += rates
        steps = statistics.median(r[1] for r in runs)
        result["levels"][level] = {"primitives_per_s": statistics.median(rates), "physics_steps_per_primitive": steps}
        print(f"| {level} | {statistics.median(rates):.1f} | {min(rates):.1f} | {max(rates):.1f} | {steps:.0f} |")
    result["primitives_per_s"] = statistics.median(all_rates)
    print(f"overall median: {result['primitives_per_s']:.1f} primitives/s")
    if args.json:
        print(json.dumps(result))


if __name__ == "__main__":
    main()
