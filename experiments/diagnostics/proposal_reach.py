"""How often a proposer's primitives lie beyond the reach of the env's action frame (issue 12).

With target-relative actions a proposal enters SAC's action space through ``ActionFrame.to_action``,
which clips what the frame cannot reach onto its edge: a push starting nearer than 5 cm or farther
than 15 cm from the target's centre, or aimed more than 30 degrees off the bearing to it (polar
default), a grasp centre more than 4 cm from the target's. The executed action is then not the one
proposed. This counts such proposals in runs' ``proposals.jsonl`` (each record carries the target's
pose it was made for), per primitive and per head component. No simulation, no LLM.

    python experiments/diagnostics/proposal_reach.py --out experiments/results/archive/proposal_reach \
        --proposals outputs/reproduce/paper/default/llm_sac_shaping__seed3/proposals.jsonl ...
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import yaml

from prompted_explore.core.run_environment import write_meta
from prompted_explore.envs.action_frame import ActionFrame, ActionFrameConfig, TargetPose
from prompted_explore.envs.primitive_schema import Primitive

ROOT = Path(__file__).resolve().parents[2]
HEADS = {"grasp": ("x offset", "y offset", "z", "yaw"),
         "push": ("angle", "distance", "deviation", "length")}  # polar; offset pushes: x, y, direction, length


def frame_from_env_config(path: Path) -> ActionFrame:
    action = dict(yaml.safe_load(path.read_text())["action"])
    action["polar_distance"] = tuple(action["polar_distance"])
    return ActionFrame(ActionFrameConfig(**action))


def read_records(path: Path) -> tuple[list[dict], int]:
    """The file's JSON records and how many lines could not be read (skipped, never fatal)."""
    records, bad = [], 0
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            bad += 1
            continue
        if isinstance(rec, dict):
            records.append(rec)
        else:
            bad += 1
    return records, bad


def count(records: list[dict], frame: ActionFrame, tol: float = 1e-6) -> dict:
    """Valid proposals with a target pose, those beyond the frame's reach, and by which component."""
    out = {name: {"valid": 0, "beyond": 0, "components": Counter()} for name in HEADS}
    for rec in records:
        prim, pose = rec.get("primitive"), rec.get("target_pose")
        if not rec.get("valid") or prim is None or pose is None:
            continue
        head = frame.unclipped_head(Primitive(prim["name"], prim["params"]), TargetPose(*pose))
        beyond = [HEADS[prim["name"]][k] for k, v in enumerate(head) if abs(v) > 1.0 + tol]
        row = out[prim["name"]]
        row["valid"] += 1
        row["beyond"] += bool(beyond)
        row["components"].update(beyond)
    return out


def to_markdown(per_file: dict[str, dict]) -> str:
    lines = ["| proposals file | primitive | valid proposals | beyond the frame's reach | by component |",
             "|---|---|---|---|---|"]
    for name, res in per_file.items():
        for prim, row in res.items():
            share = f"{row['beyond']} ({100 * row['beyond'] / row['valid']:.1f} %)" if row["valid"] else "–"
            comps = ", ".join(f"{k} {v}" for k, v in row["components"].most_common()) or "–"
            lines.append(f"| {name} | {prim} | {row['valid']} | {share} | {comps} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--proposals", type=Path, nargs="+", required=True, help="runs' proposals.jsonl files")
    ap.add_argument("--env-config", type=Path, default=ROOT / "conf" / "env" / "push_grasp.yaml")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    t0 = time.time()
    frame = frame_from_env_config(args.env_config)
    per_file = {}
    unreadable = {}
    for path in args.proposals:
        records, bad = read_records(path)
        per_file[f"{path.parent.name}/{path.name}"] = count(records, frame)
        if bad:
            unreadable[str(path)] = bad
            print(f"{path}: skipped {bad} unreadable line(s) (a run killed mid-write leaves a partial last line)",
                  file=sys.stderr)
    args.out.mkdir(parents=True, exist_ok=True)
    table = to_markdown(per_file)
    (args.out / "proposal_reach.md").write_text(table)
    write_meta(args.out, "python experiments/diagnostics/proposal_reach.py " + " ".join(sys.argv[1:] if argv is None else argv),
               ROOT, env_config=str(args.env_config), wall_time_s=round(time.time() - t0, 1), unreadable_lines=unreadable,
               results={k: {p: {**r, "components": dict(r["components"])} for p, r in v.items()} for k, v in per_file.items()})
    print(table)


if __name__ == "__main__":
    main()
