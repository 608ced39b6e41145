"""Proposers behind one interface: ``propose(abstraction) -> Proposal``.

``LLMProposer`` is Stage I of the paper: prompt -> litellm -> strict contract parse -> validator.
``HeuristicProposer`` (geometric push-then-grasp rule) and ``RandomProposer`` (uniform over the
schema's parameter space, validated like the rest) are the ablations. Whatever goes wrong — a
timeout, an outage, malformed JSON, an invalid action, an exhausted budget — the caller gets a
Proposal with ``valid=False`` and a reason, and training goes on with the policy's action.
"""

from __future__ import annotations

import logging
import time
from dataclasses import asdict, dataclass

import numpy as np

from prompted_explore.envs.primitive_schema import action_to_primitive
from prompted_explore.guidance.backends import BackendError, LiteLLMBackend
from prompted_explore.guidance.cache import ProposalCache, cache_key
from prompted_explore.guidance.contract import ContractError, parse_answer
from prompted_explore.guidance.heuristic import heuristic_primitive
from prompted_explore.guidance.prompt import PromptTemplate, prompt_hash
from prompted_explore.guidance.records import ProposalLog
from prompted_explore.guidance.validator import Validator

log = logging.getLogger(__name__)


@dataclass
class Proposal:
    primitive: object | None  # envs.primitive_schema.Primitive when parsed
    valid: bool
    reason: str  # "ok", "contract: ...", "validator/<rule>: ...", "backend: ...", "budget: ..."
    proposer: str
    raw: str | None = None
    prompt_hash: str | None = None
    latency_s: float = 0.0
    tokens_in: int = 0
    tokens_out: int = 0
    cost_usd: float = 0.0
    cache_hit: bool = False
    threads: int | None = None  # the CPU threads an in-process model answered on (None: an API, a cache hit, no model)

    def record(self) -> dict:
        d = asdict(self)
        p = self.primitive
        d["primitive"] = None if p is None else {"name": p.name, "u": p.u, "params": p.params}
        return d


CONTRACT_KINDS = (("empty answer", "empty"), ("field '", "field"), ("'u' must", "u"), ("no JSON", "no_json"),
                  ("non-finite", "non_finite"), ("nests too deeply", "nesting"))


def reason_kind(reason: str | None) -> str:
    """A proposal's reason as a short, stable category for counting: ``ok``, ``validator/<rule>``,
    ``contract/<what>`` (for a missing field: ``contract/field_<name>``), ``backend``, ``budget``."""
    if not reason:
        return "none"
    if reason == "ok":
        return "ok"
    head, _, rest = reason.partition(":")
    if head.startswith("validator/"):
        return head
    if head == "contract":
        rest = rest.strip()
        for needle, kind in CONTRACT_KINDS:
            if rest.startswith(needle):
                if kind == "field":
                    return "contract/field_" + rest[len(needle):].split("'", 1)[0]
                return f"contract/{kind}"
        return "contract/other"
    return head if head in ("backend", "budget") else "other"


def target_pose(abstraction: dict) -> list[float] | None:
    """[x, y, yaw] of the target in the scene abstraction (None when it left the table)."""
    target = abstraction.get("target")
    return None if not target else [*target["position"], target["yaw"]]


class BaseProposer:
    name = "base"

    def __init__(self, validator: Validator | None = None, log_path=None) -> None:
        self.validator = validator or Validator()
        self.log = ProposalLog(log_path) if log_path else None
        self.stats = {"proposals": 0, "valid": 0, "invalid": 0}

    def _finish(self, proposal: Proposal, abstraction: dict) -> Proposal:
        """Count the proposal and log it with the target's pose it was made for: the record then tells,
        without the run, where the proposal lay relative to the target (how often the env's action frame
        had to clip it: experiments/diagnostics/proposal_reach.py)."""
        self.stats["proposals"] += 1
        self.stats["valid" if proposal.valid else "invalid"] += 1
        if self.log is not None:
            self.log.write({**proposal.record(), "target_pose": target_pose(abstraction)})
        return proposal

    def _validated(self, prim, abstraction, **kw) -> Proposal:
        verdict = self.validator(prim, abstraction)
        reason = "ok" if verdict.valid else f"validator/{verdict.rule}: {verdict.message}"
        return Proposal(prim, verdict.valid, reason, self.name, **kw)

    def close(self) -> None:
        if self.log is not None:
            self.log.close()


class HeuristicProposer(BaseProposer):
    name = "heuristic"

    def propose(self, abstraction: dict) -> Proposal:
        t0 = time.perf_counter()
        prim = heuristic_primitive(abstraction)
        if prim is None:
            return self._finish(Proposal(None, False, "no target", self.name), abstraction)
        p = self._validated(prim, abstraction)
        p.latency_s = time.perf_counter() - t0
        return self._finish(p, abstraction)


class RandomProposer(BaseProposer):
    """Uniform over the primitive space (u and every parameter over its schema range)."""

    name = "random"

    def __init__(self, seed: int = 0, **kw) -> None:
        super().__init__(**kw)
        self.rng = np.random.default_rng(seed)

    def propose(self, abstraction: dict) -> Proposal:
        t0 = time.perf_counter()
        prim = action_to_primitive(self.rng.uniform(-1.0, 1.0, 9))
        p = self._validated(prim, abstraction)
        p.latency_s = time.perf_counter() - t0
        return self._finish(p, abstraction)


class MixtureProposer(BaseProposer):
    """A guide of controlled quality: the heuristic's primitive with probability ``q``, otherwise the random guide's
    next draw. One coin per call from its own stream (so which proposals are heuristic does not depend on what the
    random stream drew), and the random draws from ``RandomProposer``'s stream of the same seed: q = 0 proposes what
    the random guide proposes and q = 1 what the heuristic guide proposes, call for call. ``proposer`` in each
    proposal's record says which one answered (``mixture/heuristic``, ``mixture/random``)."""

    name = "mixture"

    def __init__(self, q: float, seed: int = 0, **kw) -> None:
        super().__init__(**kw)
        self.q = float(q)
        self.coin = np.random.default_rng([seed, 0x6D6978])  # "mix": a stream apart from the random draws
        self.random = RandomProposer(seed=seed, validator=self.validator)
        self.heuristic = HeuristicProposer(validator=self.validator)
        self.stats.update({"heuristic": 0, "random": 0})

    def propose(self, abstraction: dict) -> Proposal:
        source = self.heuristic if self.coin.random() < self.q else self.random
        p = source.propose(abstraction)
        p.proposer = f"{self.name}/{source.name}"
        self.stats[source.name] += 1
        return self._finish(p, abstraction)


class LLMProposer(BaseProposer):
    name = "llm"

    def __init__(
        self,
        backend: LiteLLMBackend,
        template: PromptTemplate,
        validator: Validator | None = None,
        cache: ProposalCache | None = None,
        cache_scope: dict | None = None,
        log_path=None,
        max_calls: int | None = None,
        max_cost_usd: float | None = None,
    ) -> None:
        super().__init__(validator, None)
        self.log = ProposalLog(log_path, backend.secrets) if log_path else None
        self.backend = backend
        self.template = template
        self.cache = cache
        self.cache_scope = dict(cache_scope or {})
        self.max_calls = max_calls
        self.max_cost_usd = max_cost_usd
        self.calls = 0
        self.cost_usd = 0.0
        self.failures = 0
        self._budget_warned = False
        self.name = backend.model

    def _over_budget(self) -> str | None:
        if self.max_calls is not None and self.calls >= self.max_calls:
            return f"call budget of {self.max_calls} reached"
        if self.max_cost_usd is not None and self.cost_usd >= self.max_cost_usd:
            return f"cost budget of ${self.max_cost_usd:.4f} reached"
        return None

    def propose(self, abstraction: dict) -> Proposal:
        messages = self.template.messages(abstraction)
        phash = prompt_hash(messages)
        key = cache_key(self.backend.model, messages, {**self.backend.sampling(), "template": self.template.id, **self.cache_scope})
        hit = self.cache.get(key) if self.cache is not None else None
        if hit is not None:
            text, t_in, t_out, cost, latency, threads = hit["text"], hit["tokens_in"], hit["tokens_out"], 0.0, 0.0, None
        else:
            over = self._over_budget()
            if over:
                if not self._budget_warned:
                    log.warning("LLM proposer %s: %s; no more proposals this run", self.name, over)
                    self._budget_warned = True
                return self._finish(Proposal(None, False, f"budget: {over}", self.name, prompt_hash=phash), abstraction)
            self.calls += 1
            try:
                comp = self.backend.complete(messages)
            except BackendError as err:
                self.failures += 1
                return self._finish(Proposal(None, False, f"backend: {err}", self.name, prompt_hash=phash), abstraction)
            text, t_in, t_out, cost, latency, threads = comp.text, comp.tokens_in, comp.tokens_out, comp.cost, comp.latency_s, comp.threads
            self.cost_usd += cost
            if self.cache is not None:
                self.cache.put(key, self.backend.model, text, t_in, t_out, cost)
        kw = dict(raw=text, prompt_hash=phash, latency_s=latency, tokens_in=t_in, tokens_out=t_out, cost_usd=cost,
                  cache_hit=hit is not None, threads=threads)
        try:
            prim = parse_answer(text)
        except ContractError as err:
            return self._finish(Proposal(None, False, f"contract: {err}", self.name, **kw), abstraction)
        return self._finish(self._validated(prim, abstraction, **kw), abstraction)
