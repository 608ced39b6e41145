"""Where the embedded model's time goes inside a training run, against the same calls outside it (issue 47.1).

    python experiments/diagnostics/in_run_latency.py [--seed 0] [--calls 900] [--out DIR]

Four phases, each in fresh processes, one after the other (run it on a machine with nothing else running; the
figures say what each phase ran beside):

1. ``in_run``: llm_sac_shaping at paper scale (seed S, a fresh proposal cache) with the model at the thread count
   a two-job sweep gives it (``CONCURRENT_JOBS_ENV`` = 2: one thread on this 2-core machine), beside
   sac_shaping of the same seed started the same second — Table I's two lanes. Every model call is traced
   (``call_trace``) until ``--calls`` calls; then both runs are stopped.
2. ``replay_alone``: the traced prompts, in order, in a fresh process at the same thread count, nothing beside.
3. ``replay_beside``: the same beside one sac_shaping training run (paper scale, past its learning start).
4. ``replay_alone_2t``: the same alone at two threads (what a freed core buys a call).

A replay asks the same prompts in the same order, so each call reuses the same KV prefix, evaluates the same
dynamic tokens in the same passes, and must give the same answer (counted). What differs between the phases is
only what runs beside the model: the accounting (``accounting.md``) sets each phase's median wall time per call
against its parts — on-CPU time of the calling thread, run-queue wait, other threads' CPU, the backend around the
model — and the in-run calls against the same calls replayed. Writes calls_<phase>.jsonl (the in-run one with
the prompts), accounting.md, accounting.json and meta.json.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from prompted_explore.core.cpu_share import CONCURRENT_JOBS_ENV  # noqa: E402
from prompted_explore.core.run_environment import write_meta  # noqa: E402
from prompted_explore.guidance.embedded import call_trace  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SELF = str(Path(__file__).resolve())
PHASES = ("in_run", "replay_alone", "replay_beside", "replay_alone_2t")


def train_overrides(experiment: str, seed: int, work: Path) -> list[str]:
    name = experiment
    return [f"experiment={experiment}", f"seed={seed}", "budget=paper", f"hydra.run.dir={work / name}",
            f"paths.proposal_cache={work / (name + '_cache.sqlite')}", "paths.low_level_snapshots=null",
            f"logger.tracking_uri=sqlite:///{work / (name + '_mlflow.db')}", "logger.progress_bar=false"]


def start(args: list[str], threads_share: int | None = None) -> subprocess.Popen:
    env = dict(os.environ)
    if threads_share:
        env[CONCURRENT_JOBS_ENV] = str(threads_share)
    return subprocess.Popen([sys.executable, *args], cwd=ROOT, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def neighbour(seed: int, work: Path) -> subprocess.Popen:
    return start(["-m", "prompted_explore.train", *train_overrides("sac_shaping", seed, work)], threads_share=2)


def run_in_run(seed: int, calls: int, work: Path, out: Path) -> None:
    sac = neighbour(seed, work)
    llm = start([SELF, "_train", str(out / "traces" / "calls_in_run.jsonl"), str(calls), "--",
                 *train_overrides("llm_sac_shaping", seed, work)], threads_share=2)
    try:
        llm.wait()
    finally:
        stop(llm)
        stop(sac)


def run_replay(phase: str, seed: int, work: Path, out: Path) -> None:
    threads = 2 if phase.endswith("_2t") else 1
    sac = neighbour(seed, work) if phase == "replay_beside" else None
    try:
        if sac is not None:
            time.sleep(90)  # past the neighbour's start-up and learning_starts: SAC updates running
        proc = start([SELF, "_replay", str(out / "traces" / "calls_in_run.jsonl"), str(out / "traces" / f"calls_{phase}.jsonl"),
                      str(threads), str(seed)])
        proc.wait()
        if proc.returncode:
            raise SystemExit(f"{phase}: the replay process failed ({proc.returncode})")
    finally:
        if sac is not None:
            stop(sac)


def child_train(trace_path: str, calls: str, overrides: list[str]) -> None:
    """In the in-run process: trace the model calls, stop the run after ``calls`` of them."""
    trace = call_trace.CallTrace(Path(trace_path), limit=int(calls), on_limit=lambda: os._exit(0))
    call_trace.install(trace)
    import runpy

    sys.argv = ["prompted_explore.train", *overrides]
    runpy.run_module("prompted_explore.train", run_name="__main__")  # as `python -m` runs it (Hydra finds conf/)


def child_replay(trace_path: str, out_path: str, threads: str, seed: str) -> None:
    from omegaconf import OmegaConf

    from prompted_explore.guidance.embedded import make_handler

    rows = [json.loads(line) for line in Path(trace_path).read_text().splitlines()]
    emb = OmegaConf.load(ROOT / "conf" / "proposer" / "embedded.yaml")
    handler = make_handler(n_threads=int(threads), n_ctx=emb.embedded.n_ctx, prompt_lookup=emb.embedded.prompt_lookup,
                           seed=int(seed), pruned_vocab=emb.embedded.pruned_vocab,
                           key_constraint=emb.embedded.key_constraint, prompt=emb.prompt)
    trace = call_trace.CallTrace(Path(out_path))
    call_trace.install(trace)
    differ = call_trace.replay(rows, handler, trace)
    print(json.dumps({"replayed": len(rows), "answers_differ": differ}))
    handler.close()
    if differ:
        raise SystemExit(f"{differ} of {len(rows)} replayed answers differ from the in-run ones")


def med(rows: list[dict], key: str) -> float | None:
    vals = [r[key] for r in rows if r.get(key) is not None]
    return round(statistics.median(vals), 4) if vals else None


def phase_summary(rows: list[dict]) -> dict:
    out = {"calls": len(rows)}
    for key in ("wall_s", "cpu_s", "wait_s", "other_threads_cpu_s", "machine_busy", "machine_steal", "backend_s", "tokens_in",
                "reused", "dynamic", "passes", "rows", "tokens_out"):
        out[key] = med(rows, key)
    out["backend_overhead_s"] = med([{"x": r["backend_s"] - r["wall_s"]} for r in rows if r.get("backend_s") is not None], "x")
    out["rest_s"] = med([{"x": r["wall_s"] - r["cpu_s"] - r["wait_s"]} for r in rows], "x")
    half = len(rows) // 2
    out["wall_first_half_s"], out["wall_second_half_s"] = med(rows[:half], "wall_s"), med(rows[half:], "wall_s")
    out["dynamic_first_half"], out["dynamic_second_half"] = med(rows[:half], "dynamic"), med(rows[half:], "dynamic")
    return out


def paired(a: list[dict], b: list[dict], key: str = "wall_s") -> float | None:
    """Median over calls of a's value over b's for the same call."""
    ratios = [x[key] / y[key] for x, y in zip(a, b, strict=False) if y[key]]
    return round(statistics.median(ratios), 3) if ratios else None


def traces(out: Path) -> dict[str, list[dict]]:
    files = {p: out / "traces" / f"calls_{p}.jsonl" for p in PHASES}
    return {p: [json.loads(line) for line in f.read_text().splitlines()] for p, f in files.items() if f.exists()}


CSV_FIELDS = ("wall_s", "cpu_s", "wait_s", "other_threads_cpu_s", "machine_busy", "threads")


def write_calls_csv(out: Path) -> None:
    """One row per call: what it computed (in-run) and each phase's times for it (the prompts stay in traces/)."""
    import csv

    rows = traces(out)
    base = rows["in_run"]
    with (out / "calls.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["call", "t_s", "tokens_in", "reused", "dynamic", "passes", "rows", "backend_s",
                    *(f"{p}.{k}" for p in rows for k in CSV_FIELDS)])
        for i, r in enumerate(base):
            times = [rows[p][i][k] if i < len(rows[p]) else "" for p in rows for k in CSV_FIELDS]
            w.writerow([i, r["t_s"], r["tokens_in"], r["reused"], r["dynamic"], r["passes"], r["rows"], r["backend_s"], *times])


def cost_model(rows: list[dict]) -> dict:
    """Least squares of a call's on-CPU seconds on what it computed: per call, per dynamic token, per forward pass
    and per logits row (replay_alone: nothing beside, so the CPU time is the work's)."""
    import numpy as np

    x = np.array([[1.0, r["dynamic"], r["passes"], r["rows"]] for r in rows])
    y = np.array([r["cpu_s"] for r in rows])
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    pred = x @ coef
    return {"per_call_s": round(float(coef[0]), 4), "per_dynamic_token_s": round(float(coef[1]), 5),
            "per_pass_s": round(float(coef[2]), 4), "per_row_s": round(float(coef[3]), 5),
            "median_abs_error": round(float(np.median(np.abs(pred - y) / y)), 3)}


def predict(model: dict, row: dict) -> float:
    return (model["per_call_s"] + model["per_dynamic_token_s"] * row["dynamic"] + model["per_pass_s"] * row["passes"]
            + model["per_row_s"] * row["rows"])


def account(out: Path) -> dict:
    rows = traces(out)
    n = min(len(r) for r in rows.values())
    rows = {p: r[:n] for p, r in rows.items()}
    summary = {p: phase_summary(r) for p, r in rows.items()}
    ratios = {f"{a}/{b}": {"wall": paired(rows[a], rows[b]), "cpu": paired(rows[a], rows[b], "cpu_s")}
              for a, b in (("in_run", "replay_alone"), ("in_run", "replay_beside"), ("replay_beside", "replay_alone"),
                           ("replay_alone", "replay_alone_2t")) if a in rows and b in rows}
    same_work = all(x["passes"] == y["passes"] and x["dynamic"] == y["dynamic"] for r in rows.values()
                    for x, y in zip(rows["in_run"], r, strict=False))
    acc = {"calls": n, "phases": summary, "paired_ratios": ratios, "same_work_in_every_phase": same_work}
    if "replay_alone" in rows:
        model = cost_model(rows["replay_alone"][1:])  # the first call evaluates the whole prompt: its own case
        acc["cost_model_1_thread"] = model
        acc["in_run_median_predicted_s"] = round(statistics.median(predict(model, r) for r in rows["in_run"][1:]), 4)
    return acc


def table(acc: dict) -> str:
    cols = ("wall_s", "cpu_s", "wait_s", "rest_s", "other_threads_cpu_s", "backend_overhead_s", "machine_busy",
            "dynamic", "reused", "passes", "rows", "wall_first_half_s", "wall_second_half_s")
    lines = ["| phase | calls | " + " | ".join(cols) + " |", "|---|---|" + "---|" * len(cols)]
    for phase, s in acc["phases"].items():
        lines.append(f"| {phase} | {s['calls']} | " + " | ".join("" if s[c] is None else f"{s[c]:g}" for c in cols) + " |")
    lines += ["", "| paired (same call) | wall ratio, median | on-CPU ratio, median |", "|---|---|---|"]
    lines += [f"| {k} | {v['wall']} | {v['cpu']} |" for k, v in acc["paired_ratios"].items()]
    lines += ["", f"same dynamic tokens and passes in every phase: {acc['same_work_in_every_phase']}"]
    if "cost_model_1_thread" in acc:
        m = acc["cost_model_1_thread"]
        lines += ["", f"cost model (replay_alone, on-CPU s = a + b dynamic + c passes + d rows): a {m['per_call_s']} s, "
                  f"b {m['per_dynamic_token_s'] * 1000:.2f} ms/token, c {m['per_pass_s'] * 1000:.1f} ms/pass, "
                  f"d {m['per_row_s'] * 1000:.2f} ms/row; median error {m['median_abs_error']:.1%}; in-run median "
                  f"predicted {acc['in_run_median_predicted_s']} s against {acc['phases']['in_run']['wall_s']} s measured"]
    return "\n".join(lines)


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "_train":
        return child_train(sys.argv[2], sys.argv[3], sys.argv[5:])
    if len(sys.argv) > 1 and sys.argv[1] == "_replay":
        return child_replay(*sys.argv[2:6])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--calls", type=int, default=900)
    ap.add_argument("--phases", nargs="+", default=list(PHASES), choices=PHASES)
    ap.add_argument("--out", type=Path, default=ROOT / "experiments" / "results" / "proposer" / "in_run_latency")
    ap.add_argument("--account-only", action="store_true", help="only the accounting, from DIR/traces/")
    args = ap.parse_args()
    if args.account_only:
        args.phases = []
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="in_run_latency_") as tmp:
        for phase in args.phases:
            (args.out / "traces" / f"calls_{phase}.jsonl").unlink(missing_ok=True)
            t = time.time()
            run_in_run(args.seed, args.calls, Path(tmp), args.out) if phase == "in_run" else \
                run_replay(phase, args.seed, Path(tmp), args.out)
            print(f"{phase}: {time.time() - t:.0f} s", flush=True)
    acc = account(args.out)
    write_calls_csv(args.out)
    (args.out / "accounting.json").write_text(json.dumps(acc, indent=1) + "\n")
    (args.out / "accounting.md").write_text(table(acc) + "\n")
    if not args.account_only:
        write_meta(args.out, "python experiments/diagnostics/in_run_latency.py " + " ".join(sys.argv[1:]), ROOT,
                   wall_time_s=round(time.time() - t0, 1), calls=acc["calls"], seed=args.seed)
    print(table(acc))


if __name__ == "__main__":
    main()
