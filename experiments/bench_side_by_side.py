"""What the embedded LLM costs a run, side by side as Table I runs it (issue 47.3).

    python experiments/bench_side_by_side.py [--seed 0] [--budget paper] [--out DIR]

One two-job joblib sweep, ``experiment=sac_shaping,llm_sac_shaping``, one seed, from a fresh proposal cache and
no SAC-phase snapshot, into a throw-away MLflow store: the two jobs share the machine's cores as Table I's two
lanes do. Prints each job's wall time (its MLflow run, start to end), their ratio, and the LLM job's model calls
(``proposals.jsonl``: the proposals not answered from the run's own cache) — count, median, p95, the median of
the first and the last 200 calls, the prompt tokens, and the threads the model got (the run's
``embedded_threads`` tag and, from issue 47's fix on, each call's ``threads``). ``--out`` keeps the figures
(``side_by_side.json``) and the per-call table (``calls.csv``) for docs/benchmarks.md.

Wall times are this machine's on this day: compare the ratio of two invocations on the same machine, and say
what ran beside them.
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = ("sac_shaping", "llm_sac_shaping")


def sweep_command(seed: int, budget: str, work: Path) -> list[str]:
    return [sys.executable, "-m", "prompted_explore.train", "-m", f"experiment={','.join(EXPERIMENTS)}",
            f"seed={seed}", f"budget={budget}", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2",
            f"hydra.sweep.dir={work / 'sweep'}", f"paths.proposal_cache={work / 'proposal_cache.sqlite'}",
            "paths.low_level_snapshots=null", f"logger.tracking_uri=sqlite:///{work / 'mlflow.db'}",
            "logger.progress_bar=false"]


def job_runs(tracking_uri: str) -> dict[str, dict]:
    """Each job's MLflow run: its experiment name (tag), wall seconds, tags and metrics."""
    from mlflow.tracking import MlflowClient

    client = MlflowClient(tracking_uri)
    out = {}
    for exp in client.search_experiments():
        for run in client.search_runs([exp.experiment_id]):
            name = run.data.tags.get("mlflow.runName", "")
            if name.split("__seed")[0] not in EXPERIMENTS:
                continue  # the sweep's parent run
            out[name.split("__seed")[0]] = {"wall_s": (run.info.end_time - run.info.start_time) / 1000.0, "tags": run.data.tags,
                         "metrics": run.data.metrics, "status": run.info.status}
    return out


def call_rows(proposals: Path) -> list[dict]:
    """The model calls of a run: its proposals not answered from the cache, in order."""
    rows = []
    for line in proposals.read_text().splitlines():
        rec = json.loads(line)
        if rec.get("cache_hit"):
            continue
        rows.append({"call": len(rows), "latency_s": rec.get("latency_s", 0.0), "tokens_in": rec.get("tokens_in", 0),
                     "tokens_out": rec.get("tokens_out", 0), "threads": rec.get("threads", "")})
    return rows


def median(values: list[float]) -> float:
    return round(statistics.median(values), 3) if values else float("nan")


def summarise(runs: dict[str, dict], rows: list[dict], sweep_s: float) -> dict:
    llm, sac = runs["llm_sac_shaping"], runs["sac_shaping"]
    lat = [r["latency_s"] for r in rows]
    threads = [r["threads"] for r in rows if r["threads"] != ""]
    return {
        "sweep_s": round(sweep_s, 1), "sac_shaping_s": round(sac["wall_s"], 1), "llm_sac_shaping_s": round(llm["wall_s"], 1),
        "ratio": round(llm["wall_s"] / sac["wall_s"], 3), "status": {"sac_shaping": sac["status"], "llm_sac_shaping": llm["status"]},
        "proposal_s": round(llm["metrics"].get("perf/proposal_s", float("nan")), 1), "model_calls": len(lat),
        "call_median_s": median(lat), "call_p95_s": round(sorted(lat)[int(0.95 * (len(lat) - 1))], 3) if lat else None,
        "first_200_median_s": median(lat[:200]), "last_200_median_s": median(lat[-200:]),
        "tokens_in_median": median([r["tokens_in"] for r in rows]), "embedded_threads_tag": llm["tags"].get("embedded_threads"),
        "threads_per_call": {str(t): threads.count(t) for t in sorted(set(threads))} if threads else None,
        "final_success": {"sac_shaping": sac["metrics"].get("final/success_rate"),
                          "llm_sac_shaping": llm["metrics"].get("final/success_rate")},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--budget", default="paper")
    ap.add_argument("--out", type=Path, help="folder for side_by_side.json and calls.csv")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench_side_by_side_"))
    cmd = sweep_command(args.seed, args.budget, work)
    print("$", " ".join(cmd), flush=True)
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    sweep_s = time.perf_counter() - t0
    runs = job_runs(f"sqlite:///{work / 'mlflow.db'}")
    proposals = next((work / "sweep").glob("llm_sac_shaping*/proposals.jsonl"))
    rows = call_rows(proposals)
    summary = {"seed": args.seed, "budget": args.budget, **summarise(runs, rows, sweep_s)}
    print(json.dumps(summary, indent=1))
    print(f"LLM+SAC + shaping / SAC + shaping: {summary['ratio']:.2f}x ({summary['llm_sac_shaping_s']:.0f} s against "
          f"{summary['sac_shaping_s']:.0f} s); {summary['model_calls']} model calls, median {summary['call_median_s']:.3f} s")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "side_by_side.json").write_text(json.dumps(summary, indent=1) + "\n")
        with (args.out / "calls.csv").open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["call"])
            writer.writeheader()
            writer.writerows(rows)
        print(f"-> {args.out}")


if __name__ == "__main__":
    main()
