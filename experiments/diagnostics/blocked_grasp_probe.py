"""Does a high pocket need its push? Scripted policies per occlusion level, blocked grasps closing vs aborted.

For each ``env.motion.blocked_grasp`` mode and level, over seeded scenes (seeds 7000+): the geometric
heuristic (push-then-grasp), one centred grasp (offset 0, the target's axis, 2.5 cm high) and up to five
centred grasps in a row, with the blocks those grasps moved. Run: ``python experiments/diagnostics/blocked_grasp_probe.py 20``.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import sys

import numpy as np

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.primitive_schema import GRASP
from prompted_explore.evaluation.policies import heuristic_policy


def centred_grasp() -> np.ndarray:
    a = np.zeros(9, np.float32)
    a[0], a[3] = 1.0, GRASP.spec("z").to_normalized(0.025)
    return a


def heuristic_episode(env: PushGraspEnv, seed: int, level: str) -> tuple[bool, int]:
    policy = heuristic_policy(env.encode_primitive)
    obs, info = env.reset(seed=seed, options={"occlusion": level})
    for t in range(env.cfg.task.max_primitives):  # noqa: B007 - t is the episode's length after the loop
        obs, _, term, trunc, info = env.step(policy(obs, info))
        if term or trunc:
            break
    return bool(info["success"]), t + 1


def repeated_grasps(env: PushGraspEnv, seed: int, level: str, tries: int = 5) -> tuple[bool, bool, int]:
    """(first grasp won, won within ``tries``, blocks moved by them)."""
    env.reset(seed=seed, options={"occlusion": level})
    moved = 0
    for t in range(tries):
        _, _, term, _, info = env.step(centred_grasp())
        moved += len(info["outcome"]["blocks_moved"])
        if term:
            return t == 0 and bool(info["success"]), bool(info["success"]), moved
    return False, False, moved


def main(n: int) -> None:
    print("| blocked_grasp | level | heuristic wins | heuristic primitives | one centred grasp | <= 5 centred grasps | blocks moved by them |")
    print("|---|---|---|---|---|---|---|")
    for mode in ("close", "abort"):
        env = PushGraspEnv(config={"motion": {"blocked_grasp": mode}, "action": {"frame": "target"}})
        for level in ("low", "medium", "high"):
            heur = [heuristic_episode(env, 7000 + i, level) for i in range(n)]
            grasps = [repeated_grasps(env, 7000 + i, level) for i in range(n)]
            print(f"| {mode} | {level} | {sum(w for w, _ in heur)}/{n} | {np.mean([s for _, s in heur]):.1f} | "
                  f"{sum(g[0] for g in grasps)}/{n} | {sum(g[1] for g in grasps)}/{n} | {sum(g[2] for g in grasps)} |")
        env.close()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
