"""Evaluate proposers one step at a time on seeded scenes of every occlusion level.

    python experiments/eval_proposer.py --proposers random heuristic embedded [--per-level 20] [--json]
    python experiments/eval_proposer.py --proposers gpt-4o-mini            # needs OPENAI_API_KEY
    python experiments/eval_proposer.py --proposers openai/local --api-base http://127.0.0.1:8011/v1
    python experiments/eval_proposer.py --proposers openai_text      # a base model behind /v1/completions

A name is a config in conf/proposer/ (random, heuristic, embedded, embedded_full_vocab, gpt4o_mini, ...)
or any litellm model string. For each scene: one proposal; JSON-valid (the answer satisfies the
output contract), validator-pass, then the valid proposal is executed once: a grasp counts if the
target is held and lifted, a push if it widens the target's free gap (the room of its best closing
axis, min over the axis' two sides, grows by > 5 mm). Latency is per proposal after one warm-up
call (which loads the model and fills the prompt-prefix cache).

Three scene sets (``--scenes``): ``fresh`` — a freshly sampled scene per seed, no history, as a
benchmark sees it; ``training`` — the states training asks about: the same kind of seeded scene after
1-4 uniformly random primitives in the training action frame (blocks scattered by stray pushes,
failed grasps in the history), each rolled out from its own seed and replayed to its last
non-terminal state, so the set is reproducible; ``decisions`` — the guide-quality benchmark's fixed decision
set (issue 46.2): scenes of the held-out evaluation range (conf/eval_set/heldout.yaml, at an index no run
evaluates on) after 0-3 steps of guided early training (each the heuristic's primitive with probability 0.8, the
window's starting epsilon, else a uniformly random one), so the states are the ones a guided run visits.

    make eval-proposer PROPOSER="heuristic random mixture@0.5 embedded"    # 80 decisions a level, 240 in all

Per decision the proposal is executed once and scored by what it does: *progress* (a grasp that lifts the target,
or a push that widens its free gap by > 5 mm: frees it or lowers its occlusion), *worse* (the free gap shrinks by
> 5 mm, or the target is lost), or neither; an invalid proposal is not executed. ``mixture@Q`` is the mixture guide
at q = Q. The cost (calls, tokens, seconds) is printed. Every answer is also counted by reason
(``proposers.reason_kind``), which explains a gap between the two sets. Writes Markdown and CSV under
--out; with --json the last line is one JSON object keyed by "<proposer> [<set>]".
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import csv
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from prompted_explore.core.cpu_share import busy_job
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.factory import build_proposer, load_proposer_config
from prompted_explore.guidance.proposers import reason_kind

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = {p.stem for p in (ROOT / "conf" / "proposer").glob("*.yaml")}
SCENE_SETS = ("fresh", "training", "decisions")
HELDOUT = ROOT / "conf" / "eval_set" / "heldout.yaml"
DECISION_INDEX = 99  # seed_offset + 10,000 x 99 + i: the held-out range, at a seed index no run evaluates on
GUIDED_EPSILON = 0.8  # the share of the heuristic's primitives in the pre-steps: the window's starting epsilon
TRAINING_ENV = ROOT / "conf" / "env" / "push_grasp.yaml"  # the action frame training acts in


def fresh_states(env: PushGraspEnv, per_level: int, seed: int):
    """(level, abstraction) of a freshly sampled scene per seed; the env is left in that state."""
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            _, info = env.reset(seed=seed + 1000 * li + i, options={"occlusion": level})
            yield level, info["abstraction"]


def training_like_states(env: PushGraspEnv, per_level: int, seed: int):
    """(level, abstraction) after 1-4 random primitives from a seeded scene, replayed to the last
    state that is not terminal and still has its target (the env is left in that state)."""
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            scene_seed = seed + 50_000 + 1000 * li + i
            rng = np.random.default_rng(scene_seed)
            actions = [rng.uniform(-1, 1, env.action_space.shape).astype(np.float32) for _ in range(1 + i % 4)]
            _, info = env.reset(seed=scene_seed, options={"occlusion": level})
            kept = 0
            for a in actions:
                _, _, term, trunc, nxt = env.step(a)
                if term or trunc or nxt["abstraction"]["target"] is None:
                    break
                kept += 1
            _, info = env.reset(seed=scene_seed, options={"occlusion": level})  # replay the kept prefix
            for a in actions[:kept]:
                _, _, _, _, info = env.step(a)
            yield level, info["abstraction"]


def decision_states(env: PushGraspEnv, per_level: int, seed: int = 0):
    """(level, abstraction) of the fixed decision set: a held-out scene after 0-3 guided steps (heuristic with
    probability GUIDED_EPSILON, else uniform random), replayed to the last state that is not terminal and still
    has its target. ``seed`` is ignored: the set is fixed, so every proposer is scored on the same decisions."""
    from prompted_explore.guidance.heuristic import heuristic_primitive

    offset = int(yaml.safe_load(HELDOUT.read_text())["seed_offset"]) + 10_000 * DECISION_INDEX
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            scene_seed = offset + 1000 * li + i
            rng = np.random.default_rng(scene_seed)
            _, info = env.reset(seed=scene_seed, options={"occlusion": level})
            actions = []
            for _ in range(i % 4):
                prim = heuristic_primitive(info["abstraction"]) if rng.random() < GUIDED_EPSILON else None
                a = (env.encode_primitive(prim, np.zeros(4, dtype=np.float32)) if prim is not None
                     else rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
                _, _, term, trunc, nxt = env.step(a)
                if term or trunc or nxt["abstraction"]["target"] is None:
                    break
                actions.append(a)
                info = nxt
            _, info = env.reset(seed=scene_seed, options={"occlusion": level})  # replay the kept prefix
            for a in actions:
                _, _, _, _, info = env.step(a)
            yield level, info["abstraction"]


def free_gap(ab: dict) -> float:
    t = ab.get("target")
    if t is None:
        return 0.0
    g = [s["gap"] for s in t["sides"]]
    return max(min(g[0], g[2]), min(g[1], g[3]))


def proposer_config(name: str, api_base: str | None) -> dict:
    if name.startswith("mixture@"):  # the mixture guide at a given quality
        return {**load_proposer_config("mixture"), "q": float(name.split("@", 1)[1])}
    if name in CONFIGS:
        cfg = load_proposer_config(name)
        if api_base and cfg.get("kind") == "llm" and not str(cfg["model"]).startswith("embedded/"):
            cfg["api_base"] = api_base  # e.g. openai_text against the server given here
        return cfg
    cfg = load_proposer_config("openai_compatible" if api_base else "gpt4o_mini")
    cfg.update(model=name, api_base=api_base, api_key_env=None if api_base else cfg.get("api_key_env"))
    return cfg


def evaluate(name: str, cfg: dict, per_level: int, seed: int, workdir: Path, scene_set: str = "fresh"
             ) -> tuple[dict, list[dict]]:
    env_cfg = yaml.safe_load(TRAINING_ENV.read_text()) if scene_set == "training" else {}
    env = PushGraspEnv(config=env_cfg)
    proposer = build_proposer(cfg, workdir / f"{name.replace('/', '_')}_{scene_set}", seed=seed)
    _, info = env.reset(seed=10_000 + seed)
    proposer.propose(info["abstraction"])  # warm-up: model load and prefix cache
    states = {"training": training_like_states, "decisions": decision_states}.get(scene_set, fresh_states)
    rows = []
    t_wall = time.perf_counter()
    for level, ab in states(env, per_level, seed):
        before = free_gap(ab)
        p = proposer.propose(ab)
        json_ok = p.primitive is not None or p.reason.startswith("validator")
        row = {"proposer": name, "scenes": scene_set, "level": level, "json_valid": json_ok, "valid": p.valid,
               "reason": p.reason[:80], "reason_kind": reason_kind(p.reason), "history": len(ab["last_actions"]),
               "primitive": p.primitive.name if p.primitive else "", "latency_s": p.latency_s,
               "tokens_in": p.tokens_in, "tokens_out": p.tokens_out, "cost_usd": p.cost_usd,
               "grasp_held": None, "push_widened": None, "progress": False, "worse": False}
        if p.valid:  # executed in the env's own action frame
            _, _, _, _, info2 = env.step(env.encode_primitive(p.primitive, np.zeros(4, dtype=np.float32)))
            after = info2["abstraction"]
            if p.primitive.name == "grasp":
                row["grasp_held"] = bool(info2["success"])
            else:
                row["push_widened"] = free_gap(after) > before + 0.005
            row["progress"] = bool(row["grasp_held"] or row["push_widened"])
            row["worse"] = not row["progress"] and (after["target"] is None or free_gap(after) < before - 0.005)
        rows.append(row)
    wall = time.perf_counter() - t_wall
    proposer.close()
    env.close()
    summary = summarize(rows)
    summary["wall_s"] = wall
    return summary, rows


def summarize(rows: list[dict]) -> dict:
    def pct(xs):
        xs = [x for x in xs if x is not None]
        return 100.0 * sum(xs) / len(xs) if xs else float("nan")

    lat = [r["latency_s"] for r in rows]
    grasps = [r["grasp_held"] for r in rows if r["grasp_held"] is not None]
    pushes = [r["push_widened"] for r in rows if r["push_widened"] is not None]
    useful = [bool(r["grasp_held"] or r["push_widened"]) for r in rows]
    out = {
        "n": len(rows),
        "json_valid_pct": pct([r["json_valid"] for r in rows]),
        "valid_pct": pct([r["valid"] for r in rows]),
        "grasp_held_pct": pct(grasps),
        "push_widened_pct": pct(pushes),
        "useful_step_pct": pct(useful),
        "progress_pct": pct([r["progress"] for r in rows]),
        "worse_pct": pct([r["worse"] for r in rows]),
        "calls": len(rows),
        "latency_total_s": float(sum(lat)),
        "grasps": len(grasps),
        "pushes": len(pushes),
        "latency_p50_s": float(np.percentile(lat, 50)),
        "latency_p95_s": float(np.percentile(lat, 95)),
        "tokens_in_mean": float(np.mean([r["tokens_in"] for r in rows])),
        "tokens_out_mean": float(np.mean([r["tokens_out"] for r in rows])),
        "cost_usd_total": float(sum(r["cost_usd"] for r in rows)),
    }
    for level in LEVELS:
        rs = [r for r in rows if r["level"] == level]
        out[f"useful_step_pct/{level}"] = pct([bool(r["grasp_held"] or r["push_widened"]) for r in rs])
    kinds: dict[str, int] = {}
    for r in rows:
        kinds[r["reason_kind"]] = kinds.get(r["reason_kind"], 0) + 1
    out["reasons"] = dict(sorted(kinds.items(), key=lambda kv: -kv[1]))
    return out


def markdown(results: dict) -> str:
    head = ("| proposer | n | JSON-valid % | validator-pass % | grasp held % (n) | push widened gap % (n) | useful step % "
            "| low / medium / high | latency p50 / p95 (s) | tokens in / out | cost $ |")
    lines = [head, "|" + "---|" * 11]
    for name, s in results.items():
        lines.append(
            f"| {name} | {s['n']} | {s['json_valid_pct']:.0f} | {s['valid_pct']:.0f} | {s['grasp_held_pct']:.0f} ({s['grasps']}) "
            f"| {s['push_widened_pct']:.0f} ({s['pushes']}) | {s['useful_step_pct']:.0f} | "
            f"{s['useful_step_pct/low']:.0f} / {s['useful_step_pct/medium']:.0f} / {s['useful_step_pct/high']:.0f} | "
            f"{s['latency_p50_s']:.3f} / {s['latency_p95_s']:.3f} | {s['tokens_in_mean']:.0f} / {s['tokens_out_mean']:.0f} "
            f"| {s['cost_usd_total']:.4f} |"
        )
    lines += ["", "| proposer [scenes] | decisions | valid % | progress % | worse % | calls | tokens in / out | proposer s | wall s |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, s in results.items():
        lines.append(f"| {name} | {s['n']} | {s['valid_pct']:.1f} | {s['progress_pct']:.1f} | {s['worse_pct']:.1f} | "
                     f"{s['calls']} | {s['tokens_in_mean'] * s['n']:,.0f} / {s['tokens_out_mean'] * s['n']:,.0f} | "
                     f"{s['latency_total_s']:.1f} | {s.get('wall_s', float('nan')):.1f} |")
    lines += ["", "| proposer [scenes] | answers by reason (proposers.reason_kind) |", "|---|---|"]
    for name, s in results.items():
        lines.append(f"| {name} | " + ", ".join(f"{k} {v}" for k, v in s["reasons"].items()) + " |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--proposers", nargs="+", default=["random", "heuristic", "embedded"])
    ap.add_argument("--per-level", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--api-base", default=None, help="OpenAI-compatible server for litellm model names")
    ap.add_argument("--scenes", nargs="+", choices=SCENE_SETS, default=list(SCENE_SETS))
    ap.add_argument("--out", type=Path, default=Path("outputs/eval_proposer"))
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    results, all_rows = {}, []
    with tempfile.TemporaryDirectory() as tmp, busy_job():  # a job: a training run beside it leaves it a core
        for name in args.proposers:
            for scene_set in args.scenes:
                summary, rows = evaluate(name, proposer_config(name, args.api_base), args.per_level, args.seed,
                                         Path(tmp), scene_set)
                results[f"{name} [{scene_set}]"] = summary
                all_rows += rows
    md = markdown(results)
    (args.out / "proposers.md").write_text(md + "\n")
    with (args.out / "proposals.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(all_rows[0]))
        w.writeheader()
        w.writerows(all_rows)
    with (args.out / "summary.csv").open("w", newline="") as f:
        keys = [k for k in next(iter(results.values())) if k != "reasons"]
        w = csv.writer(f)
        w.writerow(["proposer", *keys])
        for name, s in results.items():
            w.writerow([name, *[s[k] for k in keys]])
    from prompted_explore.core.run_environment import write_meta

    write_meta(args.out, "python experiments/eval_proposer.py " + " ".join(sys.argv[1:]), Path(__file__).resolve().parents[1],
               wall_time_s=round(time.time() - t0, 1), proposers=args.proposers, per_level=args.per_level)
    print(md)
    if args.json:
        print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
