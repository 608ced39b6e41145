"""Every random stream of a run, derived from its one seed in one place.

The offsets are what they always were (the mixer's coin has drawn from ``seed + 17`` since the first
runs): changing one would change every committed run, so they are spelled here once and read from here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RunSeeds:
    learner: int     # SB3's seed (SAC, and the gate's PPO): networks, replay sampling, the env's first reset
    proposer: int    # the proposer's own generator (the random proposer adds its config's seed)
    mixer: int       # the epsilon-greedy coin: offset so it never shares a stream with the learner
    evaluation: int  # picks the evaluation episodes (with eval_set.seed_offset, evaluation.evaluator)
    gif: int         # the reset of the final episode rendered as a GIF

    @classmethod
    def of(cls, seed: int) -> RunSeeds:
        return cls(learner=seed, proposer=seed, mixer=seed + 17, evaluation=seed, gif=seed)
