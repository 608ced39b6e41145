"""epsilon-greedy mixing of validated proposals with the policy's own action.

With probability epsilon_t the mixer asks the proposer; a valid proposal is executed (source
``llm``), anything else — no proposal, an invalid one, a proposer outage — falls back to the policy's
action (source ``policy``). The proposer is never called once epsilon_t is 0 (t >= T_guide). The
coin comes from the mixer's own seeded generator. ``reasons`` counts every answer by its reason
(``proposers.reason_kind``: ok, contract/..., validator/<rule>, backend, budget): what the replay
buffer was offered, per run, checkpointed with the coin.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np

from prompted_explore.envs.primitive_schema import Primitive, primitive_to_action
from prompted_explore.guidance.proposers import reason_kind
from prompted_explore.guidance.schedule import EpsilonSchedule

Source = Literal["llm", "policy"]
# world primitive + the policy's unused head -> action in the env's action frame (PushGraspEnv.encode_primitive)
Encoder = Callable[[Primitive, np.ndarray], np.ndarray]


class SupportsPropose(Protocol):
    def propose(self, abstraction: dict): ...


@dataclass
class MixDecision:
    action: np.ndarray
    source: Source
    epsilon: float
    asked: bool  # the coin said "ask the proposer"
    proposal: object | None = None


@dataclass
class EpsilonGreedyMixer:
    proposer: SupportsPropose
    schedule: EpsilonSchedule
    seed: int = 0
    counts: Counter = field(default_factory=Counter)
    reasons: Counter = field(default_factory=Counter)
    proposal_seconds: float = 0.0  # wall time spent in the proposer (perf/proposal_s): what the guide costs a run

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def act(self, t: int, abstraction: dict, policy_action: np.ndarray, encode: Encoder = primitive_to_action) -> MixDecision:
        """The action to execute at env step ``t`` and where it came from; ``encode`` writes a
        proposal in the env's action frame (the world frame unless given)."""
        eps = self.schedule(t)
        if eps <= 0.0 or self.rng.random() >= eps:
            self.counts["policy"] += 1
            return MixDecision(np.asarray(policy_action, dtype=np.float32), "policy", eps, False)
        self.counts["asked"] += 1
        t0 = time.perf_counter()
        proposal = self.proposer.propose(abstraction)
        self.proposal_seconds += time.perf_counter() - t0
        self.reasons[reason_kind(getattr(proposal, "reason", None))] += 1
        prim = getattr(proposal, "primitive", None)
        if prim is None or not getattr(proposal, "valid", False):
            self.counts["fallback"] += 1
            self.counts["policy"] += 1
            return MixDecision(np.asarray(policy_action, dtype=np.float32), "policy", eps, True, proposal)
        self.counts["llm"] += 1
        # keep the unused head of the policy's action so the stored transition stays a plain action
        pa = np.asarray(policy_action, dtype=np.float32)
        other = pa[5:9] if prim.name == "grasp" else pa[1:5]
        return MixDecision(np.asarray(encode(prim, other), dtype=np.float32), "llm", eps, True, proposal)

    def state(self) -> dict:
        """RNG and counters, for checkpoints."""
        return {"rng": self.rng.bit_generator.state, "counts": dict(self.counts), "reasons": dict(self.reasons),
                "proposal_seconds": self.proposal_seconds}

    def valid_rate(self) -> float | None:
        """Share of the answers so far that were valid (None before the first)."""
        n = sum(self.reasons.values())
        return self.reasons.get("ok", 0) / n if n else None

    def load_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self.counts = Counter(state["counts"])
        self.reasons = Counter(state.get("reasons", {}))  # absent in checkpoints written before it was counted
        self.proposal_seconds = float(state.get("proposal_seconds", 0.0))  # likewise
