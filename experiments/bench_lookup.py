"""Benchmark the embedded model's greedy decoding policies on the compact prompt.

    python experiments/bench_lookup.py [--per-level 10] [--repeats 2] [--threads 2] [--json] [--out DIR]
    # a decoder change re-checked against committed plain-greedy answers, without rerunning the slow plain policy:
    python experiments/bench_lookup.py --per-level 67 --repeats 1 --threads 1 --policies lookup_pruned lookup_pruned_keys \
        --reference experiments/results/proposer/bench_lookup_2026-12-17/answers.json

Decoding policies of ``guidance.embedded.lookup_decoding.LookupGenerator`` on two llama contexts, interleaved
scene by scene in one process (the machine's speed drifts; side by side is the only fair way):

- ``plain``: no drafting — one forward pass per answer token (plain greedy decoding);
- ``lookup_v1``: the first prompt-lookup policy (longest recent 8-gram, 16-token drafts, the prompt
  evaluated in a pass of its own);
- ``lookup``: the current drafting policy (opening draft verified with the prompt, latest 4-gram,
  48-token drafts that end before the stop token) on the full model;
- ``lookup_pruned``: the same policy on the pruned-vocabulary copy of the model
  (``guidance.embedded.pruned_vocab``) in its own llama context;
- ``lookup_pruned_keys``: that, with the answer's keys constrained to the primitive ``u`` selected
  (``lookup_decoding.KeyConstraint``) — the embedded proposer's default — on the same context.

- ``lookup_pruned_keys_static_only``: the default as it was before 2026-12-17, when the KV cache kept only the
  static prefix between calls (the prompt's last user message evaluated every time).

Each policy has its own llama context, so before every timed call its KV cache holds the previous scene's
prompt, as in training (the next call evaluates the tokens after their common prefix). Prints per
policy the median and 95th-percentile latency, forward passes and logits rows per answer, and how
many answers equal plain greedy decoding (this run's ``plain`` policy, or ``--reference``'s plain answers for the
same prompts: refused if the prompts differ); with --json the last line is one JSON object.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from prompted_explore.core.env_settings import env_settings
from prompted_explore.core.run_environment import write_meta
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.embedded import flatten, model_path
from prompted_explore.guidance.embedded.lookup_decoding import KeyConstraint, LookupGenerator
from prompted_explore.guidance.embedded.model import load_llama
from prompted_explore.guidance.embedded.pruned_vocab import prepare
from prompted_explore.guidance.prompt import PromptTemplate

ROOT = Path(__file__).resolve().parents[1]
POLICIES = {
    "plain": dict(max_draft=0, opening_ngram=0),
    "lookup_v1": dict(ngram=8, max_draft=16, opening_ngram=0),
    "lookup": dict(),
}


def scene_prompts(per_level: int, template: str, env_name: str) -> tuple[list[str], str]:
    """The prompts, and the static prefix they share (the text before the last user message)."""
    tpl = PromptTemplate.load(template)
    env = PushGraspEnv(config=env_settings(env_name))
    prompts, statics = [], set()
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            _, info = env.reset(seed=1000 * li + i, options={"occlusion": level})
            messages = tpl.messages(info["abstraction"])
            prompts.append(flatten(messages))
            statics.add(flatten(messages[:-1]))
    env.close()
    assert len(statics) == 1, "the template's static part differs between scenes"
    return prompts, statics.pop()


ALL_POLICIES = (*POLICIES, "lookup_pruned", "lookup_pruned_keys", "lookup_pruned_keys_static_only")


def contexts(threads: int, template: str, policies: tuple[str, ...] = ALL_POLICIES) -> tuple[dict, object]:
    """One llama context per policy (each sees the prompts in training's order, so its KV cache holds the
    previous scene's prompt), the full model or the pruned copy over ``template``'s vocabulary; and the pruned
    vocabulary to close."""
    path, vocab = prepare(model_path(), PromptTemplate.load(template).vocabulary_text())
    gens = {name: LookupGenerator(load_llama(model_path(), 2048, threads, 0), **pol) for name, pol in POLICIES.items()
            if name in policies}
    for name, constraint in (("lookup_pruned", None), ("lookup_pruned_keys", KeyConstraint()),
                             ("lookup_pruned_keys_static_only", KeyConstraint())):
        if name in policies:
            gens[name] = LookupGenerator(load_llama(path, 2048, threads, 0), vocab=vocab, constraint=constraint)
    return gens, vocab


def reference_answers(path: Path | None, prompts: list[str]) -> list[str] | None:
    """The plain-greedy answers of an earlier run's answers.json, for exactly these prompts."""
    if path is None:
        return None
    ref = json.loads(path.read_text())
    if ref["prompts"] != prompts:
        raise SystemExit(f"--reference {path}: its prompts are not this run's (same --per-level, --template, --env?)")
    return ref["answers"]["plain"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-level", type=int, default=10)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--template", default="compact_v1")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--policies", nargs="+", choices=ALL_POLICIES, default=list(ALL_POLICIES))
    ap.add_argument("--reference", type=Path, default=None,
                    help="answers.json whose plain answers are the reference (else this run's plain policy)")
    ap.add_argument("--out", type=Path, default=None, help="also write the prompts and every policy's answers here")
    ap.add_argument("--env", default="push_grasp", help="a conf/env/ environment: push_grasp (the training default); figures recorded before 2026-12-17 used push_grasp_world, the then-bare PushGraspEnv()")
    args = ap.parse_args()

    t_start = time.time()
    prompts, static = scene_prompts(args.per_level, args.template, args.env)
    reference = reference_answers(args.reference, prompts)
    if reference is None and "plain" not in args.policies:
        ap.error("without --reference the plain policy is the reference: include it in --policies")
    gens, vocab = contexts(args.threads, args.template, tuple(args.policies))
    n_static = len(vocab.tokenize(static.encode("utf-8"), add_bos=True, special=False))
    for gen in gens.values():
        gen.generate(prompts[-1], 64)  # fill each context's KV cache (not timed)
    lat, passes, rows, answers = ({n: [] for n in gens} for _ in range(4))
    for rep in range(args.repeats):
        for prompt in prompts:
            for name, gen in gens.items():
                if name.endswith("_static_only"):  # the decoder before 2026-12-17: only the static prefix kept
                    gen.llm._ctx.kv_cache_seq_rm(-1, n_static, -1)
                    gen.cached = gen.cached[:n_static]
                gen.passes = gen.rows = 0
                t0 = time.perf_counter()
                text, _, _ = gen.generate(prompt, 64)
                lat[name].append(time.perf_counter() - t0)
                passes[name].append(gen.passes)
                rows[name].append(gen.rows)
                if rep == 0:
                    answers[name].append(text)
    for gen in gens.values():
        gen.llm.close()
    vocab.close()
    result = report(prompts, args, lat, passes, rows, answers, reference or answers["plain"])
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "answers.json").write_text(json.dumps({"prompts": prompts, "answers": answers}, indent=1) + "\n")
        (args.out / "result.json").write_text(json.dumps(result, indent=1) + "\n")
        write_meta(args.out, "python experiments/bench_lookup.py " + " ".join(sys.argv[1:]), ROOT,
                   wall_time_s=round(time.time() - t_start, 1), threads=args.threads, prompts=len(prompts))
    if args.json:
        print(json.dumps(result))


def report(prompts, args, lat, passes, rows, answers, plain) -> dict:
    """Print the table; return it as a dict. The plain-greedy reference: the full model's plain policy;
    the pruned policies answer over the pruned vocabulary, which holds every token a plain answer used."""
    result = {}
    print(f"{len(prompts)} scenes x {args.repeats} repeats, {args.threads} threads, template {args.template}")
    print("| policy | latency p50 / p95 (s) | passes / answer | logits rows / answer | equal to plain greedy |")
    print("|---|---|---|---|---|")
    for name in lat:
        same = sum(a == b for a, b in zip(answers[name], plain))
        r = dict(latency_p50_s=round(statistics.median(lat[name]), 4),
                 latency_p95_s=round(float(np.percentile(lat[name], 95)), 4),
                 passes=statistics.median(passes[name]), rows=statistics.median(rows[name]),
                 equal_to_plain=f"{same}/{len(prompts)}")
        result[name] = r
        print(f"| {name} | {r['latency_p50_s']:.3f} / {r['latency_p95_s']:.3f} | {r['passes']:g} | {r['rows']:g} | {r['equal_to_plain']} |")
    return result


if __name__ == "__main__":
    main()
