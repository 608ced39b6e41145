"""Benchmark the full training loop (env + collection + SAC updates): env steps per second.

    python experiments/bench_train.py [--steps 600] [--repeats 3] [--json]

Three settings, side by side in one process: SAC with guidance off; SAC with the heuristic proposer
inside the guidance window; SAC with the embedded LLM inside the window (eps = 1 -> 0 over the
measured steps). Each measurement starts after learning_starts (updates are running) and is the
median over repeats. One torch thread; no MLflow (logging is batched at checkpoints, tracking.metric_buffer; its cost is not part of this figure).
``off-world-v0`` is ``off`` in the first calibration's setting (world-frame actions, metres,
automatic entropy temperature, Eq. (1) v0), to show what the calibrated defaults cost per step.
``off-sb3-update`` is ``off`` with stable-baselines3's stock ``SAC.train`` and default Adam, for the
side-by-side figure of what GuidedSAC's bit-identical update saves.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from omegaconf import open_dict

from prompted_explore.run.config_compose import compose_train, with_paths


def cfg_for(setting: str, steps: int, seed: int):
    over = {"off": ["guidance=off"], "off-sb3-update": ["guidance=off"],
            "off-world-v0": ["guidance=off", "env=push_grasp_world", "shaping=push_first_v0", "algo.ent_coef=auto"], "heuristic": ["proposer=heuristic"], "embedded": ["proposer=embedded"]}[setting]
    cfg = compose_train([*over, f"seed={seed}", "algo.learning_starts=200"])
    # a fresh folder and no proposal cache: no answers from an earlier invocation
    with_paths(cfg, tempfile.mkdtemp(prefix=f"bench_train_{setting}_"))
    with open_dict(cfg):
        cfg.guidance.t_guide = 0 if setting.startswith("off") else 200 + steps
    return cfg


def measure(setting: str, steps: int, seed: int) -> float:
    from stable_baselines3.common.callbacks import BaseCallback

    from prompted_explore.run.builders import build_env, build_mixer, build_model

    cfg = cfg_for(setting, steps, seed)
    env = build_env(cfg, training=True)
    mixer, proposer = build_mixer(cfg, Path(cfg.paths.output_dir))
    model = build_model(cfg, env, mixer)
    if setting == "off-sb3-update":
        from stable_baselines3 import SAC

        model.train = SAC.train.__get__(model)
        # (ent_coef_optimizer is None at the default fixed temperature, algo.ent_coef)
        for opt in (o for o in (model.actor.optimizer, model.critic.optimizer, model.ent_coef_optimizer) if o is not None):
            for group in opt.param_groups:
                group["foreach"] = None  # torch's default: the per-tensor loop on CPU
    if proposer is not None and setting == "embedded":
        env.reset(seed=seed)
        proposer.propose(env.get_wrapper_attr("scene_abstraction")())  # load the model outside the timing
    marks = {}

    class Clock(BaseCallback):
        def _on_step(self) -> bool:
            if self.num_timesteps == cfg.algo.learning_starts:
                marks["t0"] = time.perf_counter()
            return True

    model.learn(total_timesteps=cfg.algo.learning_starts + steps, callback=Clock())
    rate = steps / (time.perf_counter() - marks["t0"])
    env.close()
    if proposer is not None:
        proposer.close()
    return rate


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=600)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--settings", nargs="+", default=["off", "heuristic", "embedded"],
                    choices=["off", "off-world-v0", "off-sb3-update", "heuristic", "embedded"])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    result = {}
    print(f"| setting | env steps/s (median of {args.repeats}) | runs |")
    print("|---|---|---|")
    runs: dict[str, list[float]] = {s: [] for s in args.settings}
    for seed in range(args.repeats):  # settings interleaved, so a slow spell of the machine hits all of them
        for setting in args.settings:
            runs[setting].append(measure(setting, args.steps, seed))
    for setting, rates in runs.items():
        result[setting] = {"steps_per_s": statistics.median(rates), "runs": rates}
        print(f"| SAC, {setting} | {statistics.median(rates):.1f} | {', '.join(f'{r:.1f}' for r in rates)} |")
    if args.json:
        print(json.dumps(result))


if __name__ == "__main__":
    main()
