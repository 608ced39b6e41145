"""The names of the files a run writes into its output folder, spelled once.

At the bottom of the package: the proposer's log (guidance), the checkpoints and snapshots (agents), the run's
orchestration (run/) and the identity check all name the same files. Renaming one here renames it everywhere
(a committed run folder keeps its old names, so these are part of the folder format)."""

from __future__ import annotations

CHECKPOINT = "checkpoint"            # the latest checkpoint (a directory, replaced atomically)
CHECKPOINT_OLD = "checkpoint.old"    # the previous one while a new one is written
IDENTITY = "identity.json"           # the config identity a checkpoint belongs to (run_identity)
CONFIG = "config.yaml"               # the resolved config
MODEL = "model.zip"                  # the final policy (SAC, or the gate's PPO); also inside a checkpoint
LOW_LEVEL = "low_level.zip"          # the gate method's SAC low level; also a snapshot's model
PROPOSALS = "proposals.jsonl"        # one record per proposal (guidance.records)
PROPOSAL_REASONS = "proposal_reasons.json"
FINAL_EVAL = "final_eval.csv"        # one row per final-evaluation episode
EVAL_HISTORY = "eval_history.json"   # the periodic evaluations
EPISODE_GIF = "episode.gif"          # one high-occlusion episode of the final policy
