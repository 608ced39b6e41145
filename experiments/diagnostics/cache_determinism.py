"""Is an LLM-guided run the same whatever the proposal cache holds? (issue 25, point 1)

Three runs of one config (default: ``make train``'s, quick budget, the embedded LLM, seed 0), each in a
fresh folder and MLflow store: with an empty cache (cold), again with another empty cache (cold again),
and with a half-warm cache (the cold run's answers, every other one deleted, so model calls and cache
hits alternate: what used to change the answers after a hit). Compares the proposals (prompt hash, raw
answer, validity, in order) and every MLflow metric except wall-clock ones.

    python experiments/diagnostics/cache_determinism.py --out experiments/results/determinism/cache [overrides ...]
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from prompted_explore.core.run_environment import write_meta
from prompted_explore.tracking.mlflow_store import import_mlflow

ROOT = Path(__file__).resolve().parents[2]
TIMING = ("perf/", "time/fps", "time/time_elapsed")  # wall-clock figures (as tests/run_fingerprint.py)


def train(work: Path, name: str, cache: Path, overrides: list[str]) -> tuple[list, dict, float]:
    uri = f"sqlite:///{work}/{name}.db"
    t0 = time.time()
    subprocess.run([sys.executable, "-m", "prompted_explore.train", *overrides, f"paths.proposal_cache={cache}",
                    f"logger.tracking_uri={uri}", f"hydra.run.dir={work / name}", "logger.progress_bar=false",
                    "logger.gif=false"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    wall = time.time() - t0
    records = [json.loads(line) for line in (work / name / "proposals.jsonl").read_text().splitlines()]
    client = import_mlflow().tracking.MlflowClient(tracking_uri=uri)
    run = client.search_runs([client.get_experiment_by_name("prompted-explore").experiment_id])[0]
    metrics = {k: sorted((m.step, m.value) for m in client.get_metric_history(run.info.run_id, k))
               for k in run.data.metrics if not k.startswith(TIMING)}
    return records, metrics, wall


def half_warm(cold: Path, half: Path) -> int:
    with sqlite3.connect(cold) as src, sqlite3.connect(half) as dst:
        src.backup(dst)
    with sqlite3.connect(half) as db:
        keys = [k for (k,) in db.execute("SELECT key FROM proposals ORDER BY created")]
        db.executemany("DELETE FROM proposals WHERE key = ?", [(k,) for k in keys[1::2]])
    return len(keys) - len(keys[1::2])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("overrides", nargs="*", default=["budget=quick", "seed=0"])
    args = ap.parse_args()
    t0 = time.time()
    work = Path(tempfile.mkdtemp(prefix="cache_determinism_"))
    runs = {"cold": train(work, "cold", work / "cold.sqlite", args.overrides)}
    runs["cold_again"] = train(work, "cold_again", work / "cold_again.sqlite", args.overrides)
    kept = half_warm(work / "cold.sqlite", work / "half.sqlite")
    runs["half_warm"] = train(work, "half_warm", work / "half.sqlite", args.overrides)
    answers = {k: [(r["prompt_hash"], r["raw"], r["valid"]) for r in recs] for k, (recs, _, _) in runs.items()}
    rows = {}
    for name, (recs, metrics, wall) in runs.items():
        rows[name] = {"proposals": len(recs), "cache_hits": sum(bool(r.get("cache_hit")) for r in recs),
                      "same_proposals_as_cold": answers[name] == answers["cold"],
                      "same_metrics_as_cold": metrics == runs["cold"][1],
                      "final_success_rate": dict(metrics).get("final/success_rate", [[None, None]])[-1][1],
                      "wall_s": round(wall, 1)}
    lines = [f"Overrides: {' '.join(args.overrides)}; the half-warm cache kept {kept} answers of the cold run.", "",
             "| run | proposals | cache hits | same proposals as cold | same metrics as cold | final success | wall s |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| {n} | {r['proposals']} | {r['cache_hits']} | {r['same_proposals_as_cold']} | {r['same_metrics_as_cold']} "
              f"| {r['final_success_rate']} | {r['wall_s']} |" for n, r in rows.items()]
    text = "\n".join(lines)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "cache_determinism.md").write_text(text + "\n")
    write_meta(args.out, "python experiments/diagnostics/cache_determinism.py " + " ".join(sys.argv[1:]), ROOT,
               wall_time_s=round(time.time() - t0, 1), results=rows, status="current")


if __name__ == "__main__":
    main()
