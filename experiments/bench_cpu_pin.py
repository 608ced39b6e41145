"""What the CPU pin (``prompted_explore.cpu_pin``) costs: ``bench_train.py`` pinned and unpinned
(``PROMPTED_EXPLORE_CPU_PIN=off``: torch, MKL, oneDNN and numpy pick their own code paths), in
separate processes (the pin acts before torch loads), alternating so a slow spell hits both.

    python experiments/bench_cpu_pin.py [--rounds 3] [--steps 400] [--settings off heuristic] [--out DIR]

Prints each round's env steps/s, the medians and the ratio unpinned / pinned per setting.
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

from prompted_explore.cpu_pin import PIN, PIN_SWITCH
from prompted_explore.run_environment import write_meta

HERE = Path(__file__).resolve().parent


def one(pinned: bool, steps: int, settings: list[str]) -> dict[str, float]:
    env = {k: v for k, v in os.environ.items() if k not in PIN}  # unpinned: the libraries' own defaults
    env[PIN_SWITCH] = "on" if pinned else "off"
    done = subprocess.run([sys.executable, str(HERE / "bench_train.py"), "--steps", str(steps), "--repeats", "1",
                           "--settings", *settings, "--json"], env=env, capture_output=True, text=True, check=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    return {s: r["steps_per_s"] for s, r in result.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--settings", nargs="+", default=["off", "heuristic"])
    ap.add_argument("--out", type=Path, help="write bench_cpu_pin.json and meta.json here")
    args = ap.parse_args()
    t0 = time.time()
    runs: dict[str, dict[str, list[float]]] = {"pinned": {}, "unpinned": {}}
    for _ in range(args.rounds):
        for label, pinned in (("pinned", True), ("unpinned", False)):
            for s, rate in one(pinned, args.steps, args.settings).items():
                runs[label].setdefault(s, []).append(rate)
    print(f"| setting | pinned env steps/s (median of {args.rounds}) | unpinned | unpinned / pinned |")
    print("|---|---|---|---|")
    summary = {}
    for s in args.settings:
        p, u = statistics.median(runs["pinned"][s]), statistics.median(runs["unpinned"][s])
        summary[s] = {"pinned": p, "unpinned": u, "ratio_unpinned_over_pinned": u / p}
        print(f"| {s} | {p:.1f} ({', '.join(f'{r:.1f}' for r in runs['pinned'][s])}) "
              f"| {u:.1f} ({', '.join(f'{r:.1f}' for r in runs['unpinned'][s])}) | {u / p:.3f} |")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench_cpu_pin.json").write_text(json.dumps({"runs": runs, "summary": summary}, indent=1) + "\n")
        write_meta(args.out, "python experiments/bench_cpu_pin.py " + " ".join(sys.argv[1:]), HERE,
                   wall_time_s=round(time.time() - t0, 1), rounds=args.rounds, steps=args.steps)


if __name__ == "__main__":
    main()
