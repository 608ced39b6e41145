"""Evaluate proposers one step at a time on seeded scenes of every occlusion level.

    python experiments/eval_proposer.py --proposers random heuristic embedded [--per-level 20] [--json]
    python experiments/eval_proposer.py --proposers gpt-4o-mini            # needs OPENAI_API_KEY
    python experiments/eval_proposer.py --proposers openai/local --api-base http://127.0.0.1:8011/v1

A name is a config in conf/proposer/ (random, heuristic, embedded, embedded_full_vocab, gpt4o_mini, ...)
or any litellm model string. For each scene: one proposal; JSON-valid (the answer satisfies the
output contract), validator-pass, then the valid proposal is executed once: a grasp counts if the
target is held and lifted, a push if it widens the target's free gap (the room of its best closing
axis, min over the axis' two sides, grows by > 5 mm). Latency is per proposal after one warm-up
call (which loads the model and fills the prompt-prefix cache). Writes Markdown and CSV under --out;
with --json the last line is one JSON object keyed by proposer.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.primitive_schema import primitive_to_action
from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.factory import build_proposer, load_proposer_config

CONFIGS = {p.stem for p in (Path(__file__).resolve().parents[1] / "conf" / "proposer").glob("*.yaml")}


def free_gap(ab: dict) -> float:
    t = ab.get("target")
    if t is None:
        return 0.0
    g = [s["gap"] for s in t["sides"]]
    return max(min(g[0], g[2]), min(g[1], g[3]))


def proposer_config(name: str, api_base: str | None) -> dict:
    if name in CONFIGS:
        return load_proposer_config(name)
    cfg = load_proposer_config("openai_compatible" if api_base else "gpt4o_mini")
    cfg.update(model=name, api_base=api_base, api_key_env=None if api_base else cfg.get("api_key_env"))
    return cfg


def evaluate(name: str, cfg: dict, per_level: int, seed: int, workdir: Path) -> tuple[dict, list[dict]]:
    env = PushGraspEnv()
    proposer = build_proposer(cfg, workdir / name.replace("/", "_"), seed=seed)
    _, info = env.reset(seed=10_000 + seed)
    proposer.propose(info["abstraction"])  # warm-up: model load and prefix cache
    rows = []
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            _, info = env.reset(seed=seed + 1000 * li + i, options={"occlusion": level})
            before = free_gap(info["abstraction"])
            p = proposer.propose(info["abstraction"])
            json_ok = p.primitive is not None or p.reason.startswith("validator")
            row = {"proposer": name, "level": level, "json_valid": json_ok, "valid": p.valid, "reason": p.reason[:80],
                   "primitive": p.primitive.name if p.primitive else "", "latency_s": p.latency_s,
                   "tokens_in": p.tokens_in, "tokens_out": p.tokens_out, "cost_usd": p.cost_usd,
                   "grasp_held": None, "push_widened": None}
            if p.valid:
                _, _, _, _, info2 = env.step(primitive_to_action(p.primitive))
                if p.primitive.name == "grasp":
                    row["grasp_held"] = bool(info2["success"])
                else:
                    row["push_widened"] = free_gap(info2["abstraction"]) > before + 0.005
            rows.append(row)
    proposer.close()
    env.close()
    return summarize(rows), rows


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
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--proposers", nargs="+", default=["random", "heuristic", "embedded"])
    ap.add_argument("--per-level", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--api-base", default=None, help="OpenAI-compatible server for litellm model names")
    ap.add_argument("--out", type=Path, default=Path("outputs/eval_proposer"))
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    results, all_rows = {}, []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.proposers:
            summary, rows = evaluate(name, proposer_config(name, args.api_base), args.per_level, args.seed, Path(tmp))
            results[name] = summary
            all_rows += rows
    md = markdown(results)
    (args.out / "proposers.md").write_text(md + "\n")
    with (args.out / "proposals.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(all_rows[0]))
        w.writeheader()
        w.writerows(all_rows)
    with (args.out / "summary.csv").open("w", newline="") as f:
        keys = list(next(iter(results.values())))
        w = csv.writer(f)
        w.writerow(["proposer", *keys])
        for name, s in results.items():
            w.writerow([name, *[s[k] for k in keys]])
    print(md)
    if args.json:
        print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
