"""Table I's PPO gate against the SAC low level it starts from, from the gate runs' own folders.

A Table I gate run (``experiment=llm_sac_ppo_gate``) trains SAC to the phase boundary, saves that low
level (``low_level.zip``), trains the gate over it and writes its final evaluation (``final_eval.csv``).
The fair comparison for "the gate is not worse than the SAC it starts from" is that low level alone on
the very same final evaluation (same seed, same seeded scenes and scene files) — not the LLM+SAC run's
policy after 30,000 steps, which kept training. This evaluates each ``low_level.zip`` with
``gate_calibration.evaluate_low_level`` and prints, per seed, both successes and their difference.

    python -m prompted_explore.campaign.gate_vs_low_level --run 4=outputs/reproduce/paper/default/llm_sac_ppo_gate__seed4 \\
        --out experiments/results/archive/paper/seed_4
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
from pathlib import Path

import pandas as pd

from prompted_explore.campaign.gate_calibration import evaluate_low_level, grasp_rate, markdown  # noqa: E402
from prompted_explore.core.run_files import FINAL_EVAL, LOW_LEVEL


def compare(seed: int, run_dir: Path) -> dict:
    """One seed: the low level alone and the gate, on the gate run's final evaluation."""
    low = evaluate_low_level(run_dir / LOW_LEVEL, seed)
    gate = pd.read_csv(run_dir / FINAL_EVAL)
    if len(gate) != low["episodes"]:
        raise SystemExit(f"{run_dir}: the gate was evaluated on {len(gate)} episodes, the low level on {low['episodes']}")
    gate_success = float(gate.success.mean())
    return {"seed": seed, "low_success": low["success"], "gate_success": gate_success,
            "gate_minus_low": gate_success - low["success"], "low_grasp_rate": low["grasp_rate"],
            "gate_grasp_rate": grasp_rate(gate), "low_pushes": low["pushes"], "gate_pushes": int(gate.pushes.sum()),
            "episodes": low["episodes"], "run_dir": str(run_dir)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", nargs="+", required=True, metavar="SEED=DIR", help="gate run folders by seed")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    runs = {int(s): Path(p).resolve() for s, p in (item.split("=", 1) for item in args.run)}
    for d in runs.values():
        if not (d / LOW_LEVEL).exists() or not (d / FINAL_EVAL).exists():
            raise SystemExit(f"{d}: not a finished gate run folder ({LOW_LEVEL} and {FINAL_EVAL} expected)")
    table = pd.DataFrame([compare(seed, d) for seed, d in sorted(runs.items())])
    args.out.mkdir(parents=True, exist_ok=True)
    table.drop(columns="run_dir").to_csv(args.out / "gate_vs_low_level.csv", index=False)
    text = markdown(table.drop(columns="run_dir"))
    (args.out / "gate_vs_low_level.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
