"""How often a uniformly random push clears a high pocket, per push parameterisation (issue 12's diagnosis).

SAC explores around its current mean, so the share of the push head's box that clears a pocket says how
often exploration can stumble on the push a high-occlusion scene needs. For each action setting this
draws high-occlusion scenes (seeded), skips the few whose target already has a free closing axis,
executes one push with a uniformly random push head (seeded generator) and counts the pushes after
which the target has a free closing axis (the scene abstraction's ``free_grasp_yaws``). The heuristic's
clearing push on the same scenes is the reference. No learning, no LLM.

    python experiments/diagnostics/push_reach.py --scenes 600 --out experiments/results/archive/push_reach
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import sys
import time
from pathlib import Path

import numpy as np

from prompted_explore.core.run_environment import write_meta
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.guidance.heuristic import push_candidates

SETTINGS = {
    "offset, world direction (env=push_grasp_offset)": {"frame": "target", "push_start": "offset"},
    "offset, bearing direction (c21)": {"frame": "target", "push_start": "offset", "push_direction": "bearing"},
    "polar around the target (c31, the default)": {"frame": "target", "push_start": "polar"},
}


def clears(env: PushGraspEnv, action: np.ndarray) -> bool:
    info = env.step(action)[4]
    target = info["abstraction"]["target"]
    return bool(target and target["free_grasp_yaws"])


def measure(action_cfg: dict, n_scenes: int, seed: int) -> dict:
    """Random pushes and the heuristic's push on the same high pockets, in one action setting."""
    env = PushGraspEnv(config={"action": action_cfg, "motion": {"blocked_grasp": "abort"}})
    rng = np.random.default_rng(seed)
    random_hits = heuristic_hits = pockets = 0
    for i in range(n_scenes):
        _, info = env.reset(seed=seed + i, options={"occlusion": "high"})
        if info["abstraction"]["target"]["free_grasp_yaws"]:
            continue
        pockets += 1
        head = rng.uniform(-1.0, 1.0, 9).astype(np.float32)
        head[0] = -1.0
        random_hits += clears(env, head)
        pushes = push_candidates(env.reset(seed=seed + i, options={"occlusion": "high"})[1]["abstraction"])
        heuristic_hits += bool(pushes) and clears(env, env.encode_primitive(pushes[0]))
    env.close()
    return {"pockets": pockets, "random_clears": random_hits, "heuristic_clears": heuristic_hits}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=150)
    ap.add_argument("--seed", type=int, default=5000)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    started = time.perf_counter()
    rows = {name: measure(cfg, args.scenes, args.seed) for name, cfg in SETTINGS.items()}
    lines = ["| push parameterisation | high pockets | random pushes that clear one | the heuristic's push |",
             "|---|---|---|---|"]
    for name, r in rows.items():
        lines.append(f"| {name} | {r['pockets']} | {r['random_clears']} ({100 * r['random_clears'] / r['pockets']:.1f} %) "
                     f"| {r['heuristic_clears']} ({100 * r['heuristic_clears'] / r['pockets']:.1f} %) |")
    text = "\n".join(lines)
    print(text)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "push_reach.md").write_text(text + "\n")
        write_meta(args.out, "python " + " ".join(sys.argv), Path(__file__).parent,
                   wall_time_s=round(time.perf_counter() - started, 1), results=rows)


if __name__ == "__main__":
    main()
