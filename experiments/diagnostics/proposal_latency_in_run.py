"""Why a proposal takes twice as long inside a run as in the profile (issue 26.1's unexplained gap).

    python experiments/diagnostics/proposal_latency_in_run.py [--scenes 24] [--gradient-steps 0 8 64 64+idle] [--out DIR]

One process, as a run is built (``guidance.factory.build_proposer`` with conf/proposer/embedded.yaml at one thread,
the default SAC of conf/algo/sac.yaml over the paper env with 600 transitions in its replay buffer), so
the model, the KV prefix and the allocator are the run's. For each training-like scene (seeded resets, then a few
random primitives so the scene is mid-episode as in a run) it times the proposal after ``k`` SAC gradient steps for
every ``k`` of ``--gradient-steps``, the conditions interleaved scene by scene (each scene gets one ``k``, rotating,
so no prompt repeats and no answer comes from the cache): whatever slows the whole machine hits every condition
alike, and the medians' ratio is what SAC updates between proposals cost the next one. Also records the prompt's
token count, since in-run prompts are longer than the profile's fresh scenes. ``k+idle`` sleeps 0.5 s after the
``k`` steps: a slowdown that idling removes is the CPU's state (frequency, another process's turn), one that stays
is the caches the updates evicted. Writes latency.md, latency.json and
meta.json.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from prompted_explore.core.run_environment import write_meta  # noqa: E402
from prompted_explore.envs.scene import LEVELS  # noqa: E402
from prompted_explore.guidance.factory import build_proposer  # noqa: E402
from prompted_explore.run.builders import build_env, build_model  # noqa: E402
from prompted_explore.run.config_compose import compose_train, with_paths  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def mid_episode_scenes(env, n: int, rng: np.random.Generator) -> list[dict]:
    """Abstractions of seeded scenes after 0-3 random primitives (still unsolved)."""
    out = []
    while len(out) < n:
        _, info = env.reset(seed=int(rng.integers(1 << 30)), options={"occlusion": LEVELS[len(out) % len(LEVELS)]})
        done = False
        for _ in range(int(rng.integers(0, 4))):
            _, _, term, trunc, info = env.step(env.action_space.sample())
            if term or trunc:
                done = True
                break
        if not done:
            out.append(env.get_wrapper_attr("scene_abstraction")())
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", type=int, default=24)
    ap.add_argument("--gradient-steps", nargs="+", default=["0", "8", "64", "64+idle"])
    ap.add_argument("--out", type=Path, default=ROOT / "experiments" / "results" / "proposer" / "latency_in_run")
    args = ap.parse_args()
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        cfg = with_paths(compose_train(["experiment=sac_shaping", "budget=paper", "algo.learning_starts=0"]), tmp)
        env = build_env(cfg, training=True)
        env.action_space.seed(0)
        model = build_model(cfg, env, None)
        model.learn(total_timesteps=600, progress_bar=False)  # a replay buffer to train on (and SAC's own warm-up)
        conf = OmegaConf.to_container(OmegaConf.load(ROOT / "conf" / "proposer" / "embedded.yaml"), resolve=True)
        conf["embedded"]["n_threads"] = 1
        proposer = build_proposer(conf, Path(tmp), seed=0, cache_path=Path(tmp) / "cache.sqlite")
        scenes = mid_episode_scenes(env, args.scenes + 1, np.random.default_rng(0))
        proposer.propose(scenes[-1])  # load the model and the static prefix (not timed)
        rows = []
        for i, ab in enumerate(scenes[:-1]):
            k = args.gradient_steps[i % len(args.gradient_steps)]
            if int(k.split("+")[0]):
                model.train(gradient_steps=int(k.split("+")[0]), batch_size=int(cfg.algo.batch_size))
            if k.endswith("+idle"):
                time.sleep(0.5)
            start = time.perf_counter()
            p = proposer.propose(ab)
            rows.append({"gradient_steps": k, "latency_s": time.perf_counter() - start, "model_latency_s": p.latency_s,
                         "tokens_in": p.tokens_in, "tokens_out": p.tokens_out, "cache_hit": bool(p.cache_hit)})
        proposer.close()
        env.close()
    lines = ["| SAC gradient steps before the proposal | proposals | median latency s | median model call s | "
             "median prompt tokens |", "|---|---|---|---|---|"]
    base = None
    for k in args.gradient_steps:
        g = [r for r in rows if r["gradient_steps"] == k and not r["cache_hit"]]
        med = statistics.median(r["latency_s"] for r in g)
        base = base or med
        lines.append(f"| {k} | {len(g)} | {med:.3f} ({med / base:.2f}x) | {statistics.median(r['model_latency_s'] for r in g):.3f} | "
                     f"{statistics.median(r['tokens_in'] for r in g):.0f} |")
    text = "\n".join(lines)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "latency.json").write_text(json.dumps(rows, indent=1))
    (args.out / "latency.md").write_text(text + "\n")
    write_meta(args.out, "python experiments/diagnostics/proposal_latency_in_run.py " + " ".join(sys.argv[1:]), ROOT,
               wall_time_s=round(time.time() - t0, 1), proposals=len(rows))
    print(text)


if __name__ == "__main__":
    main()
