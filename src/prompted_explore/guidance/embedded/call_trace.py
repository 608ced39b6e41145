"""A per-call trace of the embedded model's greedy calls: what each call computed and where its wall time went.

Installed into a process (``install``), it wraps ``LookupGenerator.generate`` and records, per call: the prompt,
its tokens, the KV prefix reused from the previous prompt, the dynamic tokens evaluated, forward passes and logits
rows, the answer; the call's wall seconds, the calling thread's on-CPU seconds and run-queue wait (seconds it was
runnable while another task had the core, ``/proc/thread-self/schedstat``), the CPU seconds of the process's other
threads, and the machine's busy share over the call (``/proc/stat``). Wrapping ``LiteLLMBackend.complete`` as well,
each row gets the whole backend call's wall seconds (litellm and the provider around the model).

Used by ``experiments/diagnostics/in_run_latency.py``; Linux only (``/proc``).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path


def _thread_sched() -> tuple[int, int]:
    run_ns, wait_ns, _ = open("/proc/thread-self/schedstat").read().split()
    return int(run_ns), int(wait_ns)


def _process_sched() -> tuple[int, int]:
    """On-CPU and run-queue ns summed over this process's threads."""
    run = wait = 0
    for tid in os.listdir("/proc/self/task"):
        try:
            r, w, _ = open(f"/proc/self/task/{tid}/schedstat").read().split()
        except OSError:  # a thread ended between the listing and the read
            continue
        run, wait = run + int(r), wait + int(w)
    return run, wait


def _machine() -> tuple[int, int, int]:
    """(busy, total, steal) jiffies of every CPU since boot (steal: time the hypervisor gave our vCPUs to others)."""
    fields = [int(x) for x in open("/proc/stat").readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    return sum(fields) - idle, sum(fields), fields[7] if len(fields) > 7 else 0


def snapshot() -> dict:
    return {"wall": time.perf_counter(), "thread": _thread_sched(), "process": _process_sched(), "machine": _machine()}


def deltas(a: dict, b: dict) -> dict:
    wall = b["wall"] - a["wall"]
    cpu, wait = ((b["thread"][i] - a["thread"][i]) / 1e9 for i in (0, 1))
    others = (b["process"][0] - a["process"][0]) / 1e9 - cpu
    busy, total, steal = (b["machine"][i] - a["machine"][i] for i in (0, 1, 2))
    return {"wall_s": round(wall, 6), "cpu_s": round(cpu, 6), "wait_s": round(wait, 6),
            "other_threads_cpu_s": round(max(others, 0.0), 6), "machine_busy": round(busy / total, 3) if total else None,
            "machine_steal": round(steal / total, 3) if total else None}


class CallTrace:
    """Rows appended to a JSONL file as calls finish (a killed process keeps the calls before it)."""

    def __init__(self, path: Path, limit: int | None = None, on_limit=None) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.file = self.path.open("a")
        self.limit, self.on_limit = limit, on_limit
        self.count = 0
        self.pending: dict | None = None  # the last generate's row, waiting for its backend call's wall time
        self.t0 = time.perf_counter()

    def write(self, row: dict) -> None:
        self.file.write(json.dumps(row) + "\n")
        self.file.flush()
        self.count += 1
        if self.limit is not None and self.count >= self.limit and self.on_limit is not None:
            self.file.close()
            self.on_limit()


def install(trace: CallTrace) -> None:
    """Wrap the generator (and the backend, when loaded in this process) so every greedy call is a row."""
    from prompted_explore.guidance.backends import LiteLLMBackend
    from prompted_explore.guidance.embedded.lookup_decoding import LookupGenerator

    generate, reuse, complete = LookupGenerator.generate, LookupGenerator._reuse, LiteLLMBackend.complete

    def traced_reuse(gen, tokens):
        gen._traced_common = reuse(gen, tokens)
        return gen._traced_common

    def traced_generate(gen, prompt, max_tokens, stop="\n"):
        passes, rows = gen.passes, gen.rows
        before = snapshot()
        text, n_in, n_out = generate(gen, prompt, max_tokens, stop)
        row = {"call": trace.count, "t_s": round(before["wall"] - trace.t0, 3), **deltas(before, snapshot()),
               "threads": gen.llm.n_threads if hasattr(gen.llm, "n_threads") else None,
               "tokens_in": n_in, "reused": gen._traced_common, "dynamic": n_in - gen._traced_common,
               "tokens_out": n_out, "passes": gen.passes - passes, "rows": gen.rows - rows, "max_tokens": max_tokens,
               "answer": text, "prompt": prompt}
        trace.pending = row
        return text, n_in, n_out

    def traced_complete(backend, messages, mock_response=None):
        t0 = time.perf_counter()
        out = complete(backend, messages, mock_response)
        row, trace.pending = trace.pending, None
        if row is not None:
            row["backend_s"] = round(time.perf_counter() - t0, 6)
            trace.write(row)
        return out

    LookupGenerator._reuse = traced_reuse
    LookupGenerator.generate = traced_generate
    LiteLLMBackend.complete = traced_complete


def replay(rows: list[dict], handler, trace: CallTrace) -> int:
    """Ask ``handler`` (an ``EmbeddedLlama``) the traced prompts in order, each row written to ``trace``;
    returns how many answers differ from the traced ones."""
    differ = 0
    for row in rows:
        handler._greedy(row["prompt"], row["max_tokens"])
        new, trace.pending = trace.pending, None
        new["backend_s"] = None
        differ += new["answer"] != row["answer"]
        trace.write(new)
    return differ
