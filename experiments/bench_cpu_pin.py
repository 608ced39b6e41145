"""What the CPU pin (``prompted_explore.core.cpu_pin``) costs: ``bench_train.py`` under each pin level
(``PROMPTED_EXPLORE_CPU_PIN=avx2|strict|off``; off: torch, MKL, oneDNN and numpy pick their own code
paths), each in its own process (the pin acts before torch loads), levels alternating within a round so
a slow spell of the machine hits all of them.

    python experiments/bench_cpu_pin.py [--rounds 3] [--steps 400] [--settings off heuristic] [--levels avx2 strict off] [--out DIR]

Prints each round's env steps/s, the medians and each level's ratio to ``off`` per setting.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from prompted_explore.core.cpu_pin import PIN_SWITCH, VARIABLES
from prompted_explore.core.run_environment import write_meta

HERE = Path(__file__).resolve().parent


def one(level: str, steps: int, settings: list[str]) -> dict[str, float]:
    env = {k: v for k, v in os.environ.items() if k not in VARIABLES}  # off: the libraries' own defaults
    env[PIN_SWITCH] = level
    done = subprocess.run([sys.executable, str(HERE / "bench_train.py"), "--steps", str(steps), "--repeats", "1",
                           "--settings", *settings, "--json"], env=env, capture_output=True, text=True, check=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    return {s: r["steps_per_s"] for s, r in result.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--settings", nargs="+", default=["off", "heuristic"])
    ap.add_argument("--levels", nargs="+", default=["avx2", "strict", "off"], choices=["avx2", "strict", "off"])
    ap.add_argument("--out", type=Path, help="write bench_cpu_pin.json and meta.json here")
    args = ap.parse_args()
    t0 = time.time()
    runs: dict[str, dict[str, list[float]]] = {lv: {} for lv in args.levels}
    for _ in range(args.rounds):
        for lv in args.levels:
            for s, rate in one(lv, args.steps, args.settings).items():
                runs[lv].setdefault(s, []).append(rate)
    base = "off" if "off" in args.levels else args.levels[0]
    print("| setting | " + " | ".join(f"{lv}: env steps/s, median of {args.rounds} (runs)" for lv in args.levels)
          + " | " + " | ".join(f"{lv} / {base}" for lv in args.levels if lv != base) + " |")
    print("|---" * (1 + 2 * len(args.levels) - 1) + "|")
    summary = {}
    for s in args.settings:
        med = {lv: statistics.median(runs[lv][s]) for lv in args.levels}
        summary[s] = {"median": med, "ratio_to_" + base: {lv: med[lv] / med[base] for lv in args.levels}}
        cells = [f"{med[lv]:.1f} ({', '.join(f'{r:.1f}' for r in runs[lv][s])})" for lv in args.levels]
        ratios = [f"{med[lv] / med[base]:.3f}" for lv in args.levels if lv != base]
        print(f"| {s} | " + " | ".join(cells + ratios) + " |")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench_cpu_pin.json").write_text(json.dumps({"runs": runs, "summary": summary}, indent=1) + "\n")
        write_meta(args.out, "python experiments/bench_cpu_pin.py " + " ".join(sys.argv[1:]), HERE,
                   wall_time_s=round(time.time() - t0, 1), rounds=args.rounds, steps=args.steps)


if __name__ == "__main__":
    main()
