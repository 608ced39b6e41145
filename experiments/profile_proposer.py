"""Where one embedded proposal's time goes, through the product's own path (issue 26).

    python experiments/profile_proposer.py [--per-level 10] [--threads 1] [--out experiments/results/proposer/profile_<date>]

Builds the default embedded proposer (``proposer=embedded``: compact prompt, pruned vocabulary, prompt-lookup
drafting, key constraint) exactly as a run does (``guidance.factory``), with its own empty proposal cache, and
asks it for the training-like scenes ``bench_lookup.py`` uses (the same seeded resets per occlusion level). Every stage
is timed by wrapping the function that does it (inclusive wall time; each stage's *own* time is its inclusive
time minus the stages inside it):

    propose                         LLMProposer.propose: everything
      render                        PromptTemplate.messages (scene abstraction -> messages)
      cache_get / cache_put         the SQLite proposal cache
      litellm                       LiteLLMBackend.complete: litellm's routing + the custom handler
        generate                    LookupGenerator.generate
          tokenize                  the prompt (vocab.tokenize)
          first_pass                the prompt's tokens after the KV prefix it shares with the previous
                                    prompt + the opening draft, one llama pass
          later_passes              each draft verification / next token (llama passes)
          choice                    the key constraint's checks (detokenize, top-k)
      parse_validate                contract parse + the validator (what is left of propose)

The *floor* printed is first_pass alone: an answer cannot cost less than evaluating the prompt's new
tokens once. Writes profile.md, profile.json (per-proposal rows) and meta.json.
"""

from __future__ import annotations

import prompted_explore  # noqa: F401  (first: pins the CPU's numeric code paths before numpy/torch load, cpu_pin)

# isort: split
import argparse
import functools
import json
import statistics
import sys
import time
from collections import defaultdict
from datetime import date
from pathlib import Path

from prompted_explore.core.env_settings import env_settings  # noqa: E402
from prompted_explore.core.run_environment import write_meta  # noqa: E402
from prompted_explore.envs.env import PushGraspEnv  # noqa: E402
from prompted_explore.envs.scene import LEVELS  # noqa: E402
from prompted_explore.guidance import backends, cache, proposers  # noqa: E402
from prompted_explore.guidance.embedded import lookup_decoding  # noqa: E402
from prompted_explore.guidance.factory import build_proposer  # noqa: E402
from prompted_explore.guidance.prompt import PromptTemplate  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
STAGES = ("propose", "render", "cache_get", "cache_put", "litellm", "generate", "tokenize", "first_pass",
          "later_passes", "choice")


class Timer:
    """Inclusive wall time per stage for the proposal in flight."""

    def __init__(self) -> None:
        self.now: dict[str, float] = defaultdict(float)
        self.passes = 0
        self.reused_tokens = 0

    def wrap(self, owner, attr: str, stage: str | None = None) -> None:
        fn = getattr(owner, attr)

        @functools.wraps(fn)
        def timed(*a, **kw):
            name = stage or attr
            if name == "decode":  # the first llama pass of a call evaluates the prompt's new tokens
                name = "first_pass" if self.passes == 0 else "later_passes"
                self.passes += 1
            t0 = time.perf_counter()
            try:
                return fn(*a, **kw)
            finally:
                self.now[name] += time.perf_counter() - t0

        setattr(owner, attr, timed)

    def take(self) -> dict[str, float]:
        out, self.now, self.passes = dict(self.now), defaultdict(float), 0
        return out


def instrument(timer: Timer, proposer) -> None:
    timer.wrap(proposers.LLMProposer, "propose")
    timer.wrap(PromptTemplate, "messages", "render")
    timer.wrap(cache.ProposalCache, "get", "cache_get")
    timer.wrap(cache.ProposalCache, "put", "cache_put")
    timer.wrap(backends.LiteLLMBackend, "complete", "litellm")
    timer.wrap(lookup_decoding.LookupGenerator, "generate")
    timer.wrap(lookup_decoding.LookupGenerator, "_decode", "decode")
    timer.wrap(lookup_decoding.LookupGenerator, "_choice", "choice")
    generate = lookup_decoding.LookupGenerator.generate

    @functools.wraps(generate)
    def with_tokenize(self, *a, **kw):  # time the vocabulary's tokenize calls made inside generate
        vocab, original = self.vocab, self.vocab.tokenize
        t = timer

        def tokenize(*ta, **tk):
            t0 = time.perf_counter()
            try:
                return original(*ta, **tk)
            finally:
                t.now["tokenize"] += time.perf_counter() - t0

        vocab.tokenize = tokenize
        try:
            return generate(self, *a, **kw)
        finally:
            del vocab.tokenize

    reuse = lookup_decoding.LookupGenerator._reuse

    @functools.wraps(reuse)
    def counted_reuse(self, tokens):  # the KV prefix this prompt shares with the previous one
        timer.reused_tokens = reuse(self, tokens)
        return timer.reused_tokens

    lookup_decoding.LookupGenerator._reuse = counted_reuse

    lookup_decoding.LookupGenerator.generate = with_tokenize


def abstractions(per_level: int, env_name: str) -> list[dict]:
    env = PushGraspEnv(config=env_settings(env_name))
    out = []
    for li, level in enumerate(LEVELS):
        for i in range(per_level):
            _, info = env.reset(seed=1000 * li + i, options={"occlusion": level})
            out.append(info["abstraction"])
    env.close()
    return out


def own_times(row: dict[str, float]) -> dict[str, float]:
    """Each stage's time minus the stages it contains."""
    g = {s: row.get(s, 0.0) for s in STAGES}
    own = dict(g)
    own["generate"] = g["generate"] - g["tokenize"] - g["first_pass"] - g["later_passes"] - g["choice"]
    own["litellm"] = g["litellm"] - g["generate"]
    own["parse_validate"] = g["propose"] - g["render"] - g["cache_get"] - g["cache_put"] - g["litellm"]
    del own["propose"]
    return own


def report(rows: list[dict], threads: int) -> str:
    total = statistics.median(r["times"]["propose"] for r in rows)
    lines = [f"{len(rows)} proposals (cold cache, one per scene), {threads} thread(s); medians per proposal:", "",
             "| stage | median ms | share of the median proposal |", "|---|---|---|"]
    for stage in ("render", "cache_get", "tokenize", "first_pass", "later_passes", "choice", "generate", "litellm",
                  "cache_put", "parse_validate"):
        ms = 1000 * statistics.median(r["own"][stage] for r in rows)
        lines.append(f"| {stage} | {ms:.1f} | {ms / (1000 * total):.1%} |")
    lines += [f"| **propose (total)** | **{1000 * total:.1f}** | 100 % |", "",
              f"llama passes per answer: median {statistics.median(r['passes'] for r in rows):g}; prompt tokens "
              f"median {statistics.median(r['tokens_in'] for r in rows):g}, of which the prefix shared with the "
              f"previous prompt (in the KV cache) {statistics.median(r['reused_tokens'] for r in rows):g}; answer tokens "
              f"{statistics.median(r['tokens_out'] for r in rows):g}.",
              f"Floor (first pass alone: the prompt's new tokens evaluated once): "
              f"{1000 * statistics.median(r['own']['first_pass'] for r in rows):.1f} ms."]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--per-level", type=int, default=10)
    ap.add_argument("--threads", type=int, default=1, help="the embedded model's threads (a 2-job sweep job: 1)")
    ap.add_argument("--out", type=Path, default=ROOT / "experiments" / "results" / "proposer" / f"profile_{date.today()}")
    ap.add_argument("--env", default="push_grasp", help="a conf/env/ environment: push_grasp (the training default); figures recorded before 2026-12-17 used push_grasp_world, the then-bare PushGraspEnv()")
    args = ap.parse_args()
    import tempfile

    from omegaconf import OmegaConf

    conf = OmegaConf.to_container(OmegaConf.load(ROOT / "conf" / "proposer" / "embedded.yaml"), resolve=True)
    conf["embedded"]["n_threads"] = args.threads
    scenes = abstractions(args.per_level, args.env)
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        proposer = build_proposer(conf, Path(tmp), seed=0, cache_path=Path(tmp) / "cache.sqlite")
        proposer.propose(scenes[-1])  # load the model and fill the KV cache (not timed)
        timer = Timer()
        instrument(timer, proposer)
        rows = []
        for ab in scenes:
            p = proposer.propose(ab)
            passes = timer.passes
            times = timer.take()
            rows.append({"times": times, "own": own_times(times), "passes": passes, "reused_tokens": timer.reused_tokens,
                         "tokens_in": p.tokens_in, "tokens_out": p.tokens_out, "valid": p.valid, "raw": p.raw})
        proposer.close()
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "profile.json").write_text(json.dumps(rows, indent=1))
    text = report(rows, args.threads)
    (args.out / "profile.md").write_text(text + "\n")
    write_meta(args.out, "python experiments/profile_proposer.py " + " ".join(sys.argv[1:]), ROOT,
               wall_time_s=round(time.time() - t0, 1), threads=args.threads, proposals=len(rows))
    print(text)


if __name__ == "__main__":
    main()
