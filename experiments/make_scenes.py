"""Regenerate a fixed evaluation scene set (12 scenes per occlusion level) from a seed.

    python experiments/make_scenes.py --out experiments/scenes --per-level 12 --seed 2026   # tuned set
    python experiments/make_scenes.py --out experiments/scenes_heldout --seed 77031         # held-out (confirm.md)
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np

from prompted_explore.envs.scene import LEVELS, SceneSampler, save_scene
from prompted_explore.envs.settings import default_env_config


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "scenes")
    ap.add_argument("--per-level", type=int, default=12)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args()
    env = default_env_config()  # the sampler's ranges and jaw geometry: conf/env/push_grasp.yaml
    sampler = SceneSampler(env.sampler, env.occlusion)
    for li, level in enumerate(LEVELS):
        rng = np.random.default_rng([args.seed, li])
        folder = args.out / level
        folder.mkdir(parents=True, exist_ok=True)
        for i in range(args.per_level):
            scene = replace(sampler.sample(rng, level), name=f"{level}_{i:03d}")
            save_scene(scene, folder / f"{scene.name}.yaml")
    print(f"wrote {args.per_level * len(LEVELS)} scenes under {args.out}")


if __name__ == "__main__":
    main()
